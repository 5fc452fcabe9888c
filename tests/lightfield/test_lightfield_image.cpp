// The light-field mode against the procedural shader itself: the demo scene's marble teapot and wood
// sphere, each baked by `bake lightfield` as `bake auto` bakes them (--arith ps: every slab sample
// shaded directly, the shader's footprint the image plane's spacing), drawn by the viewer's
// light-field mode (the depth-corrected lookup) headless on lavapipe under the validation layer,
// against a CPU reference that ray-casts the same mesh and shades each pixel's ray directly with
// the shader (double precision, no light field involved). From five cameras:
//   A: the eye on the +z slab's camera plane exactly at camera sample (N/2, N/4): one layer;
//   B: the eye on that plane midway between four camera samples (1/2, 1/2): four layers blended;
//   C: the closest the scene allows: the orbit camera at its smallest distance from the scene's
//      target, on the side of the object;
//   D: a grazing view, 2 degrees above the object's equator;
//   E: a free orbit camera off every camera plane (azimuth 35, elevation 25).
// Each: silhouette IoU >= 0.98 (object pixels of the two images: the silhouette is the rasterised
// proxy's) and a mean FLIP bound; a camera turned by 3 degrees is the control that the comparison
// can fail. Slabs: all six, block-compressed (--format bc, as `bake auto` bakes them), the teapot and
// the sphere tessellated with kMeshRes quads per chart side (the proxy the viewer draws and the
// reference casts against). What compression costs: the same planes in rgba16f, drawn from the same
// cameras, and the compressed image's mean FLIP at most 0.01 above theirs (stress test only, at
// 1280 x 720). The default run renders 256 x 256 from slabs of 16 x 16 x 128 x 128, mean FLIP
// <= 0.1; the `stress` test (lightfield_image_stress_test) 1280 x 720 from 8 x 8 x 240 x 240 (what
// `bake auto` picks for the demo within its default budget of 32 MiB), against the target mean
// FLIP <= 0.05.
// On failure: actual, reference, difference and FLIP images in the test case's own folder,
// <build>/test-output/<case>/ (the failure message names it).
#include "test_folder.hpp"
#include "test_scenes.hpp"
#include "viewer_checks.hpp"

#include "io/scene.hpp"
#include "lightfield/bvh.hpp"
#include "lightfield/container.hpp"
#include "lightfield/shading_scene.hpp"
#include "render/camera.hpp"
#include "render/image.hpp"
#include "scene/bake_object.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <fstream>

namespace {

namespace fs = std::filesystem;
using namespace reftest;

const fs::path kDemo = fs::path(SHADEBAKE_SOURCE_DIR) / "assets" / "scenes" / "demo.json";
const glm::dvec4 kBackground{0.05, 0.05, 0.06, 1.0};
constexpr int kMeshRes = 8;

// The viewport, the slabs' planes and the largest mean FLIP allowed.
struct Size {
  int width, height, camera_res, image_res;
  double max_flip;
  // > 0: also bake the same planes in rgba16f and hold the compressed image's mean FLIP to at most
  // this much above the rgba16f one's (what compression costs); 0: bc only.
  double max_added_flip = 0;
};
#ifdef SHADEBAKE_SANITIZE
// Sanitizer builds (bake and reference about 30 times slower): a smaller image and image plane.
constexpr Size kDefault{128, 128, 16, 64, 0.1};
#else
constexpr Size kDefault{256, 256, 16, 128, 0.1};
#endif
// The target for what compression may cost, at 1280 x 720 with the default run's planes
// (stress: not met yet at every camera, bake/lightfield/README.md).
constexpr Size kCompressionCost{1280, 720, 16, 128, 0.1, 0.01};
// The target at the viewport, with the planes `bake auto` picks for the demo (8 x 8 camera
// samples; bake/lightfield/README.md, "Measured").
constexpr Size kFull{1280, 720, 8, 240, 0.05};

struct Baked {
  fs::path folder;  // <case>/demo
  lightfield::LightField field;
  nlohmann::json stats;
};

Baked bake(const std::string& object, const Size& size, const std::string& format) {
  Baked r;
  const fs::path out = test_support::test_case_folder() / ("bake-" + format);
  const ProcessResult p = run_process(
      {BAKE_EXECUTABLE, "lightfield", kDemo.string(), "--only", object, "--out", out.string(), "--quiet", "--arith",
       "ps", "--no-interpolation-estimate", "--mesh-resolution", std::to_string(kMeshRes), "--camera-res",
       std::to_string(size.camera_res), "--image-res", std::to_string(size.image_res), "--format", format});
  EXPECT_EQ(p.exit_code, 0) << p.describe();
  r.folder = out / "demo";
  r.field = lightfield::load_lightfield(r.folder / object / "lightfield" / "lightfield.sblf");
  std::ifstream in(r.folder / object / "lightfield" / "stats.json");
  r.stats = nlohmann::json::parse(in);
  return r;
}

// The radiance function the light field samples, built the way `bake lightfield` builds it from the
// scene file (same mesh, material, lights and footprint), but shaded directly per ray.
lightfield::ShadingScene shading_scene(const std::string& object, double footprint) {
  const io::Scene scene = io::read_scene(kDemo);
  const io::Model* model = nullptr;
  for (const io::Model& m : scene.models)
    if (m.name == object) model = &m;
  if (!model) throw std::runtime_error("demo scene without " + object);
  const bake::BakeObject o = bake::make_bake_object(scene, *model);
  lightfield::ShadingScene r = lightfield::make_shading_scene(o.surface->tessellate(kMeshRes), o.material, o.lights);
  r.eye = o.eye;
  r.ds = r.dt = footprint;
  return r;
}

struct Reference {
  Rgba8 image;
  std::vector<std::uint8_t> covered;  // 1 where the pixel's ray meets the object
};

// One ray per pixel centre (the viewer renders without multisampling here), the nearest hit shaded
// directly; opaque where alpha >= 1/2, as the light-field mode decides.
Reference reference_image(const lightfield::ShadingScene& scene, const lightfield::Bvh& bvh,
                          const render::OrbitCamera& camera, const Size& size) {
  const lightfield::RadianceSource shade = lightfield::point_shading_source(scene);
  render::Image img;
  img.width = size.width;
  img.height = size.height;
  img.channels = 4;
  img.pixels.assign(std::size_t(size.width) * size.height * 4, 0.0f);
  Reference r;
  r.covered.assign(std::size_t(size.width) * size.height, 0);
  for (int y = 0; y < size.height; ++y)
    for (int x = 0; x < size.width; ++x) {
      const render::Ray ray = camera.ray(x + 0.5, y + 0.5, size.width, size.height);
      glm::dvec4 c = kBackground;
      if (const auto hit = bvh.intersect(lightfield::Ray{ray.origin, ray.direction})) {
        const lightfield::Radiance rad = shade(*hit, ray.direction);
        if (rad.rgba.a >= 0.5) {
          c = glm::dvec4(glm::dvec3(rad.rgba) / rad.rgba.a, 1.0);
          r.covered[std::size_t(y) * size.width + x] = 1;
        }
      }
      for (int k = 0; k < 4; ++k) img.at(x, y, k) = float(c[k]);
    }
  r.image = Rgba8{size.width, size.height, encode_like_viewer(img)};
  return r;
}

// Object pixels of a viewer image: those that differ from the background.
std::vector<std::uint8_t> object_pixels(const Rgba8& image) {
  const Rgba8 background{1, 1, encode_like_viewer(render::Image{1, 1, 4, {0.05f, 0.05f, 0.06f, 1.0f}})};
  std::vector<std::uint8_t> mask(std::size_t(image.width) * image.height, 0);
  for (std::size_t i = 0; i < mask.size(); ++i)
    for (int c = 0; c < 3; ++c)
      if (std::abs(int(image.pixels[4 * i + c]) - int(background.pixels[c])) > 1) mask[i] = 1;
  return mask;
}

double iou(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
  std::size_t both = 0, either = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    both += a[i] && b[i];
    either += a[i] || b[i];
  }
  return either ? double(both) / double(either) : 1.0;
}

// An orbit camera at `eye` looking at `target`.
render::OrbitCamera camera_at(const glm::dvec3& eye, const glm::dvec3& target) {
  render::OrbitCamera c;
  c.target = target;
  c.look_from(eye);
  return c;
}

void check_object(const std::string& object, const Size& size) {
  const Baked b = bake(object, size, "bc");
  const bool compare = size.max_added_flip > 0;
  const Baked plain = compare ? bake(object, size, "rgba16f") : Baked{};
  ASSERT_EQ(b.field.grid, (lightfield::SlabGrid{size.camera_res, size.camera_res, size.image_res, size.image_res}));
  ASSERT_EQ(b.field.slabs.size(), 6u);
  ASSERT_EQ(b.stats["acquisition"]["acquired"], false);
  ASSERT_EQ(b.field.value_format, lightfield::ValueFormat::Bc1Srgb);  // both materials are opaque
  if (compare) ASSERT_EQ(plain.field.value_format, lightfield::ValueFormat::Rgba16f);
  std::printf("%s: block compression %s, GPU bytes %.1f MiB -> %.1f MiB (%.1f:1)\n", object.c_str(),
              b.stats["compression"]["format"].get<std::string>().c_str(),
              b.stats["compression"]["gpu_bytes_before"].get<double>() / double(1 << 20),
              b.stats["compression"]["gpu_bytes_after"].get<double>() / double(1 << 20),
              b.stats["compression"]["ratio"].get<double>());
  const lightfield::ShadingScene scene = shading_scene(object, b.stats["footprint"].get<double>());
  const lightfield::Bvh bvh(scene.mesh);
  const glm::dvec3 centre = b.field.bounds.center();

  const io::Scene demo = io::read_scene(kDemo);
  const glm::dvec3 scene_target(demo.camera.target[0], demo.camera.target[1], demo.camera.target[2]);
  const double closest = (*demo.camera.distance)[0];
  auto on_camera_plane = [&](double s, double t) {
    return b.field.slabs[std::size_t(b.field.find_slab({2, 1}))].geometry.camera.point(s, t);
  };
  struct View {
    std::string name;
    render::OrbitCamera camera;
  };
  std::vector<View> views = {
      // Camera sample (N/2, N/4) of N: (4/7, 2/7) of 8, (8/15, 4/15) of 16.
      {"at-sample", camera_at(on_camera_plane(double(size.camera_res / 2) / (size.camera_res - 1),
                                              double(size.camera_res / 4) / (size.camera_res - 1)),
                              centre)},
      {"between-samples", camera_at(on_camera_plane(0.5, 0.5), centre)},
      {"closest", camera_at(scene_target + closest * glm::normalize(centre - scene_target), centre)},
  };
  render::OrbitCamera grazing;
  grazing.target = centre;
  grazing.azimuth_deg = 60;
  grazing.elevation_deg = 2;
  grazing.distance = 3.2;
  views.push_back({"grazing", grazing});
  render::OrbitCamera orbit = grazing;
  orbit.azimuth_deg = 35;
  orbit.elevation_deg = 25;
  views.push_back({"orbit", orbit});

  for (const View& v : views) {
    SCOPED_TRACE(object + ", camera " + v.name);
    const std::string name = "lightfield-" + object + "-" + v.name;
    std::vector<std::string> args = camera_args(v.camera);
    args.insert(args.end(), {"--mode", "lightfield", "--width", std::to_string(size.width), "--height",
                             std::to_string(size.height), "--samples", "1", "--background", "0.05,0.05,0.06,1"});
    const Rgba8 actual = headless(b.folder, test_support::test_case_folder() / (name + ".png"), args);
    ASSERT_EQ(actual.width, size.width);
    const Reference reference = reference_image(scene, bvh, v.camera, size);
    double flip = 0;
    EXPECT_TRUE(flip_at_most(name, actual, reference.image, size.max_flip, &flip));
    const double silhouette = iou(object_pixels(actual), reference.covered);
    EXPECT_GE(silhouette, 0.98);
    // The comparison can fail: the same image against the reference of a camera turned by 3 degrees.
    render::OrbitCamera turned = v.camera;
    turned.azimuth_deg += 3.0;
    const Reference wrong = reference_image(scene, bvh, turned, size);
    const double wrong_flip = report_mean_flip(name + "-turned", actual, wrong.image);
    EXPECT_GT(wrong_flip, flip);
    std::printf("%s: mean FLIP %.4f, silhouette IoU %.4f (turned camera: FLIP %.4f, IoU %.4f)\n", name.c_str(), flip,
                silhouette, wrong_flip, iou(object_pixels(actual), wrong.covered));
    if (!compare) continue;
    // What compression costs: the rgba16f light field of the same planes from the same camera.
    const Rgba8 uncompressed = headless(plain.folder, test_support::test_case_folder() / (name + "-rgba16f.png"), args);
    const double plain_flip = report_mean_flip(name + "-rgba16f", uncompressed, reference.image);
    EXPECT_LE(flip, plain_flip + size.max_added_flip);
    std::printf("%s: compressed %.4f, rgba16f %.4f, added %.4f\n", name.c_str(), flip, plain_flip, flip - plain_flip);
  }
}

#ifndef SHADEBAKE_LIGHTFIELD_FULL_VIEWPORT
TEST(LightFieldImage, MarbleTeapotMatchesDirectShadingFromFiveCameras) { check_object("teapot", kDefault); }

TEST(LightFieldImage, WoodSphereMatchesDirectShadingFromFiveCameras) { check_object("sphere", kDefault); }
#else
// 1280 x 720 viewports (lightfield_image_stress_test, label stress: `ctest --preset stress`).
TEST(LightFieldImage, MarbleTeapotAt1280x720) { check_object("teapot", kFull); }

TEST(LightFieldImage, WoodSphereAt1280x720) { check_object("sphere", kFull); }

TEST(LightFieldImage, CompressionCostsTheMarbleTeapotAtMost001) { check_object("teapot", kCompressionCost); }

TEST(LightFieldImage, CompressionCostsTheWoodSphereAtMost001) { check_object("sphere", kCompressionCost); }
#endif

}  // namespace
