#include "headless.hpp"

#include "frame_stats.hpp"
#include "initial_view.hpp"

#include "io/image_io.hpp"
#include "render/renderer.hpp"

#include <chrono>
#include <cstdio>

namespace viewer {

int run_headless(const render::ViewScene& scene, const Options& options) {
  render::RendererOptions ro;
  ro.validation = options.validate;
  ro.samples = options.samples;
  ro.oit_layers = options.oit_layers;
  ro.device_filter = options.device;
  render::Renderer renderer(ro);
  renderer.load(scene);
  const render::FrameView view = initial_view(scene, renderer, options);

  const int frames = std::max(options.frames, 1);
  std::vector<double> ms, opaque, translucent, output, readback;
  render::RgbaImage image;
  for (int i = 0; i < frames; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    image = renderer.render_offscreen(view, options.width, options.height);
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    const render::PassTimes p = renderer.last_pass_times();
    if (i > 0)
      opaque.push_back(p.opaque), translucent.push_back(p.translucent), output.push_back(p.output),
          readback.push_back(p.readback);
  }
  io::write_png(options.out, image.width, image.height, 4, image.pixels);

  std::printf("viewer: wrote %s (%dx%d) on %s (%s), %d samples\n", options.out.string().c_str(), image.width,
              image.height, renderer.device_name().c_str(), renderer.device_type().c_str(), renderer.samples());
  if (frames > 1) {
    // The first frame pays for pipeline warm-up; report the rest.
    const std::vector<double> steady(ms.begin() + 1, ms.end());
    std::printf("viewer: headless frame time over %zu frames: median %.3f ms (%.1f fps), first %.3f ms\n",
                steady.size(), median(steady), 1000.0 / median(steady), ms.front());
    std::printf("viewer: device time per pass (median ms): opaque %.3f, translucent %.3f, output %.3f, readback %.3f\n",
                median(opaque), median(translucent), median(output), median(readback));
  }
  if (renderer.oit_overflow() > 0)
    std::fprintf(stderr, "viewer: warning: %llu translucent fragments did not fit %d layers per pixel (--oit-layers)\n",
                 static_cast<unsigned long long>(renderer.oit_overflow()), options.oit_layers);
  for (const std::string& w : scene.warnings) std::fprintf(stderr, "viewer: warning: %s\n", w.c_str());
  if (renderer.validation_enabled()) {
    std::printf("viewer: validation messages: %zu\n", renderer.validation_messages());
    if (renderer.validation_messages() > 0) return 3;
  }
  return 0;
}

}  // namespace viewer
