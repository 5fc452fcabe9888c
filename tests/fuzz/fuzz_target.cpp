// libFuzzer target for one loader entry (fuzz_entries.hpp), named at compile time by
// SHADEBAKE_FUZZ_ENTRY (standalone/CMakeLists.txt builds one executable per entry). Built by
// scripts/fuzz.sh only.
#include <cstdlib>

#include "fuzz_entries.hpp"

#ifndef SHADEBAKE_FUZZ_ENTRY
#error "define SHADEBAKE_FUZZ_ENTRY to one of the entries of fuzz_entries.hpp"
#endif

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const shadebake::fuzz::Outcome o = shadebake::fuzz::SHADEBAKE_FUZZ_ENTRY(data, size);
  // A rejection must be a clean one-line error: anything else counts as a finding.
  if (!o.loaded && !shadebake::fuzz::clean_message(o.message)) std::abort();
  return 0;
}
