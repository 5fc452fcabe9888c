// The light-field container loader's fuzz entry (see fuzz_entries.hpp).
#include "fuzz_entries.hpp"
#include "lightfield/container.hpp"

namespace shadebake::fuzz {

Outcome load_light_field(const std::uint8_t* data, std::size_t size) {
  const std::string p = write_scratch(data, size, "input.lightfield");
  Outcome o;
  try {
    (void)lightfield::load_lightfield(p);  // read, validate, decode: what the viewer does
    o.loaded = true;
  } catch (const lightfield::FormatError& e) {  // the documented error of the container reader
    o.message = e.what();
  }
  return o;
}

}  // namespace shadebake::fuzz
