// The light-field container loader's fuzz entry (see fuzz_entries.hpp); built only where
// bake/lightfield exists (it lives on the lightfield branch until the lead merges it).
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "fuzz_entries.hpp"
#include "lightfield/container.hpp"

namespace shadebake::fuzz {

Outcome loadLightField(const std::uint8_t* data, std::size_t size) {
  const auto dir = std::filesystem::temp_directory_path() / ("shadebake-fuzz-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto p = dir / "input.lightfield";
  std::ofstream(p, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data),
                                                              static_cast<std::streamsize>(size));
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
