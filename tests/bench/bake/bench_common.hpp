#pragma once
// Shared helpers of the bake benchmarks: objects on builtin surfaces with the demo lights, timing.
#include <algorithm>
#include <chrono>
#include <ctime>
#include <string>
#include <vector>

#include "io/scene.hpp"
#include "scene/bake_object.hpp"

namespace bake::bench {

// One object: a builtin surface (object space = world space unless transform given) with a
// shader, under the default lights and camera of a single-object bake.
inline BakeObject object(const std::string& surface, const std::string& shader,
                         const io::Json& params = io::Json::object(),
                         const glm::dmat4& shader_from_object = glm::dmat4(1.0)) {
  io::Scene scene;
  scene.name = "bench";
  scene.camera = io::default_camera();
  scene.lights = io::default_lights();
  io::Model m;
  m.name = surface;
  m.surface = surface;
  m.where = "bench";
  m.material.shader = shader;
  m.material.name = shader;
  m.material.params = params;
  m.material.shader_from_object = shader_from_object;
  m.material.where = "bench";
  return make_bake_object(scene, m);
}

inline double seconds(std::chrono::steady_clock::time_point a) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count();
}

// CPU time of the calling thread: what the one-thread benchmarks measure, so that other processes
// on a shared machine do not count.
inline double thread_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

inline double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace bake::bench
