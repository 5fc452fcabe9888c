// libFuzzer target: the gltf loader(s) (see fuzz_entries.hpp). Built by scripts/fuzz.sh only.
#include <cstdlib>

#include "fuzz_entries.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const shadebake::fuzz::Outcome o = shadebake::fuzz::loadGltf(data, size);
  // A rejection must be a clean one-line error: anything else counts as a finding.
  if (!o.loaded && !shadebake::fuzz::cleanMessage(o.message)) std::abort();
  return 0;
}
