// Every model in shared/gltf-samples loads and renders headless, and its
// silhouette matches a CPU rasterisation (of an independent reading of the file) with the same
// camera: intersection over union at least 0.98, from two sides.
#include "cpu_raster.hpp"
#include "reference_gltf.hpp"
#include "test_folder.hpp"
#include "viewer_checks.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace {

namespace fs = std::filesystem;
using namespace reftest;

std::vector<std::string> sample_models() {
  std::vector<std::string> out;
  const fs::path root = fs::path(SHADEBAKE_SHARED_DIR) / "gltf-samples";
  for (const auto& e : fs::recursive_directory_iterator(root))
    if (e.path().extension() == ".gltf" || e.path().extension() == ".glb")
      out.push_back(fs::relative(e.path(), root).string());
  std::sort(out.begin(), out.end());
  return out;
}

class Silhouette : public ::testing::TestWithParam<std::string> {};

TEST_P(Silhouette, MatchesTheCpuRasterisation) {
  const fs::path file = fs::path(SHADEBAKE_SHARED_DIR) / "gltf-samples" / GetParam();
  const auto tris = reference_triangles(file);
  ASSERT_FALSE(tris.empty());
  const render::Bounds b = bounds_of(tris);
  std::string name = GetParam();
  std::replace(name.begin(), name.end(), '/', '_');
  const fs::path dir = test_support::test_folder();
  const int size = 200;
  int views = 0;
  // Multisampled (the default) and single-sampled; the last view sees flat models from behind.
  for (auto [az, el, samples] : {std::tuple{30.0, 20.0, 4}, std::tuple{-40.0, -30.0, 1}, std::tuple{200.0, -10.0, 1}}) {
    render::OrbitCamera cam;
    cam.azimuth_deg = az;
    cam.elevation_deg = el;
    cam.target = b.centre();
    cam.distance = 1.3 * std::max(b.radius(), 1e-3) / std::sin(glm::radians(cam.fov_y_deg) * 0.5);
    auto args = camera_args(cam);
    args.insert(args.end(), {"--width", std::to_string(size), "--height", std::to_string(size), "--background",
                             "0,0,0,0", "--samples", std::to_string(samples)});
    const fs::path out = dir / (name + "-" + std::to_string(views) + ".png");
    const Rgba8 img = headless(file, out, args);
    ASSERT_EQ(img.width, size);
    const auto gpu = alpha_mask(img);
    const auto cpu = rasterize_coverage(tris, cam, size, size);
    const double score = iou(gpu, cpu);
    std::printf("%s view %d (%d samples): IoU %.4f (%zu GPU, %zu CPU pixels)\n", GetParam().c_str(), views, samples,
                score, count(gpu), count(cpu));
    if (count(cpu) == 0) {
      EXPECT_EQ(count(gpu), 0u) << "the reference sees nothing (all back faces) but the viewer drew something";
    } else {
      EXPECT_GE(score, 0.98) << "view " << views;
    }
    if (score < 0.98) {
      Rgba8 a{size, size, std::vector<std::uint8_t>(std::size_t(size) * size * 4, 255)}, r = a;
      for (std::size_t p = 0; p < gpu.size(); ++p)
        for (int c = 0; c < 3; ++c) a.pixels[4 * p + c] = gpu[p] ? 0 : 255, r.pixels[4 * p + c] = cpu[p] ? 0 : 255;
      ADD_FAILURE() << "masks in " << write_failure_images(name + "-mask" + std::to_string(views), a, r);
    }
    ++views;
  }
}

INSTANTIATE_TEST_SUITE_P(GltfSamples, Silhouette, ::testing::ValuesIn(sample_models()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string n = info.param;
                           for (char& c : n)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });

}  // namespace
