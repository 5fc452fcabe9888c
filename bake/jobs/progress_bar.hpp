#pragma once
// A progress bar on stderr while one object bakes: a thread redraws it a few times a second from
// the sampler's atomic counter. On a terminal it redraws in place; otherwise (logs, tests) it only
// prints the final line, so logs stay short.
#include <atomic>
#include <chrono>
#include <string>
#include <thread>

#include "sample/adaptive_sampler.hpp"

namespace bake {

class ProgressBar {
 public:
  // enabled = false prints nothing at all.
  ProgressBar(std::string label, const sample::Progress& progress, bool enabled);
  ~ProgressBar();  // stops the thread and prints the final line
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  static std::string render(const std::string& label, double fraction, double seconds, int width = 30);

 private:
  void draw(bool final);
  std::string label_;
  const sample::Progress& progress_;
  bool enabled_;
  bool terminal_;
  std::chrono::steady_clock::time_point start_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace bake
