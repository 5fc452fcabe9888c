#include "jobs/progress_bar.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace bake {

ProgressBar::ProgressBar(std::string label, const sample::Progress& progress, bool enabled)
    : label_(std::move(label)),
      progress_(progress),
      enabled_(enabled),
      terminal_(::isatty(STDERR_FILENO) != 0),
      start_(std::chrono::steady_clock::now()) {
  if (enabled_ && terminal_)
    thread_ = std::thread([this] {
      while (!stop_.load()) {
        draw(false);
        std::this_thread::sleep_for(std::chrono::milliseconds(200));
      }
    });
}

ProgressBar::~ProgressBar() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
  if (enabled_) draw(true);
}

std::string ProgressBar::render(const std::string& label, double fraction, double seconds, int width) {
  fraction = std::clamp(fraction, 0.0, 1.0);
  const int filled = static_cast<int>(fraction * width + 0.5);
  std::string bar = label + " [" + std::string(static_cast<std::size_t>(filled), '#') +
                    std::string(static_cast<std::size_t>(width - filled), '.') + "] ";
  char tail[64];
  std::snprintf(tail, sizeof tail, "%3d%% %6.1f s", static_cast<int>(fraction * 100 + 0.5), seconds);
  return bar + tail;
}

void ProgressBar::draw(bool final) {
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double total = static_cast<double>(std::max<std::uint64_t>(1, progress_.cells_total));
  const double fraction = final ? 1.0 : static_cast<double>(progress_.cells_done.load()) / total;
  const std::string line = render(label_, fraction, seconds);
  if (terminal_)
    std::fprintf(stderr, "\r%s%s", line.c_str(), final ? "\n" : "");
  else if (final)
    std::fprintf(stderr, "%s\n", line.c_str());
  std::fflush(stderr);
}

}  // namespace bake
