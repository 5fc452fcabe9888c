#include "io/write_faults.hpp"

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace io {

namespace {

struct Fault {
  enum class Kind { None, Fail, Signal } kind = Kind::None;
  long after = 0;
};

Fault parse_fault() {
  const char* v = std::getenv("SHADEBAKE_TEST_WRITE_FAULT");
  if (!v || !*v) return {};
  const std::string s(v);
  const std::size_t colon = s.find(':');
  const std::string kind = s.substr(0, colon);
  Fault f;
  if (kind == "fail")
    f.kind = Fault::Kind::Fail;
  else if (kind == "signal")
    f.kind = Fault::Kind::Signal;
  else
    throw std::runtime_error("SHADEBAKE_TEST_WRITE_FAULT: '" + s + "' is not fail:N or signal:N");
  f.after = colon == std::string::npos ? 0 : std::stol(s.substr(colon + 1));
  return f;
}

std::atomic<long> written{0};

}  // namespace

void check_injected_write_fault(const std::filesystem::path& destination) {
  static const Fault fault = parse_fault();
  if (fault.kind == Fault::Kind::None) return;
  if (written.fetch_add(1) != fault.after) return;
  if (fault.kind == Fault::Kind::Fail)
    throw std::runtime_error("cannot write " + destination.string() + ": injected write failure");
  ::kill(::getpid(), SIGINT);  // process-directed, as from a terminal; the cleanup thread takes it
  ::pause();                   // wait here for the end instead of writing on
}

}  // namespace io
