#pragma once
// A test hook for the atomicity of bake's outputs: with SHADEBAKE_TEST_WRITE_FAULT set to
// `fail:N` the output file after the first N fails to be written (an exception, as from a full
// disk); with `signal:N` the process sends itself SIGINT there instead. Unset, it does nothing.
#include <filesystem>

namespace io {

// Called by every output file's writer just before the file is put in place.
void check_injected_write_fault(const std::filesystem::path& destination);

}  // namespace io
