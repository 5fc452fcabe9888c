#pragma once
// Objects on builtin surfaces for tests (the benchmarks' helper, shared).
#include "../bench/bake/bench_common.hpp"

namespace bake::testing {
inline BakeObject object_on(const std::string& surface, const std::string& shader,
                            const io::Json& params = io::Json::object()) {
  return bench::object(surface, shader, params);
}
}  // namespace bake::testing
