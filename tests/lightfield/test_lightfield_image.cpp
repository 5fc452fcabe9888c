// The light-field rendering of the demo scene's marble teapot (view-dependent
// highlights from the point light), made by `bake lightfield` and drawn by the viewer's light-field
// mode headless on lavapipe under the validation layer, matches a CPU reference that ray-casts the
// same mesh and shades each pixel's ray directly with the procedural shader (double precision, no
// light field involved), with mean FLIP <= 0.1, from three cameras:
//   A: the eye on the +z slab's camera plane exactly at a camera sample (8/15, 5/15): one layer,
//   B: the eye on that plane midway between four camera samples (s = t = 1/2): four layers blended,
//   C: a free orbit camera off every camera plane, whose rays use the +x, +y and +z slabs.
// Slab resolution: camera plane 16 x 16, image plane 64 x 64, slabs +x, +y, +z (the ones the three
// cameras' rays use), rgba16f; acquisition 32 x 32 (s, t) cells x 4 x 4 view cells per face, the
// teapot tessellated with 4 x 4 quads per patch (the proxy the viewer draws and the reference
// casts against). Small enough for about ten seconds of CPU time on two cores.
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
#ifdef SHADEBAKE_SANITIZE
// Sanitizer builds (bake and reference about 30 times slower): a coarser acquisition and a smaller
// image; the same cameras, slabs and FLIP bound.
constexpr int kSurfaceRes = 16, kViewRes = 2, kMeshRes = 4;
constexpr int kSize = 128;
#else
constexpr int kSurfaceRes = 32, kViewRes = 4, kMeshRes = 4;
constexpr int kSize = 256;
#endif
constexpr int kCameraRes = 16, kImageRes = 64;
const glm::dvec4 kBackground{0.05, 0.05, 0.06, 1.0};

struct Baked {
  fs::path folder;  // out/demo
  lightfield::LightField field;
  nlohmann::json stats;
};

// One bake for all cameras: in the folder of the case that asks first (under ctest each case is a
// process of its own, so that is the case itself); the renderings go to each case's own folder.
const Baked& baked() {
  static const Baked b = [] {
    Baked r;
    const fs::path out = fresh_dir("lightfield-teapot");
    const ProcessResult p = run_process({BAKE_EXECUTABLE,
                                         "lightfield",
                                         kDemo.string(),
                                         "--only",
                                         "teapot",
                                         "--out",
                                         out.string(),
                                         "--quiet",
                                         "--no-brute-force",
                                         "--surface-res",
                                         std::to_string(kSurfaceRes),
                                         "--view-res",
                                         std::to_string(kViewRes),
                                         "--mesh-resolution",
                                         std::to_string(kMeshRes),
                                         "--camera-res",
                                         std::to_string(kCameraRes),
                                         "--image-res",
                                         std::to_string(kImageRes),
                                         "--slabs",
                                         "+x,+y,+z"});
    EXPECT_EQ(p.exit_code, 0) << p.describe();
    r.folder = out / "demo";
    r.field = lightfield::load_lightfield(r.folder / "teapot" / "lightfield" / "lightfield.sblf");
    std::ifstream in(r.folder / "teapot" / "lightfield" / "stats.json");
    r.stats = nlohmann::json::parse(in);
    return r;
  }();
  return b;
}

// The radiance function the light field samples, built the way `bake lightfield` builds it from the
// scene file (same mesh, material, lights and footprint), but shaded directly per ray.
const lightfield::ShadingScene& shading_scene() {
  static const lightfield::ShadingScene s = [] {
    const io::Scene scene = io::read_scene(kDemo);
    const io::Model* teapot = nullptr;
    for (const io::Model& m : scene.models)
      if (m.name == "teapot") teapot = &m;
    if (!teapot) throw std::runtime_error("demo scene without a teapot");
    const bake::BakeObject object = bake::make_bake_object(scene, *teapot);
    lightfield::ShadingScene r =
        lightfield::make_shading_scene(object.surface->tessellate(kMeshRes), object.material, object.lights);
    r.eye = object.eye;
    r.ds = r.dt = 1.0 / kSurfaceRes;
    return r;
  }();
  return s;
}

// The reference: one ray per pixel centre (the viewer renders without multisampling here), the
// nearest hit shaded directly; opaque where alpha >= 1/2, as the light-field mode decides.
Rgba8 reference_image(const render::OrbitCamera& camera) {
  const lightfield::ShadingScene& scene = shading_scene();
  static const lightfield::Bvh bvh(scene.mesh);
  const lightfield::RadianceSource shade = lightfield::point_shading_source(scene);
  render::Image img;
  img.width = img.height = kSize;
  img.channels = 4;
  img.pixels.assign(std::size_t(kSize) * kSize * 4, 0.0f);
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const render::Ray r = camera.ray(x + 0.5, y + 0.5, kSize, kSize);
      glm::dvec4 c = kBackground;
      if (const auto hit = bvh.intersect(lightfield::Ray{r.origin, r.direction})) {
        const lightfield::Radiance rad = shade(*hit, r.direction);
        if (rad.rgba.a >= 0.5) c = glm::dvec4(glm::dvec3(rad.rgba) / rad.rgba.a, 1.0);
      }
      for (int k = 0; k < 4; ++k) img.at(x, y, k) = float(c[k]);
    }
  return Rgba8{kSize, kSize, encode_like_viewer(img)};
}

Rgba8 light_field_image(const render::OrbitCamera& camera, const std::string& name) {
  std::vector<std::string> args = camera_args(camera);
  args.insert(args.end(), {"--mode", "lightfield", "--width", std::to_string(kSize), "--height", std::to_string(kSize),
                           "--samples", "1", "--background", "0.05,0.05,0.06,1"});
  return headless(baked().folder, test_support::test_case_folder() / (name + ".png"), args);
}

// An orbit camera at `eye` looking at the light field's box centre.
render::OrbitCamera camera_at(const glm::dvec3& eye) {
  render::OrbitCamera c;
  c.target = baked().field.bounds.center();
  c.look_from(eye);
  return c;
}

glm::dvec3 on_camera_plane(lightfield::SlabId id, double s, double t) {
  const lightfield::LightField& f = baked().field;
  const int k = f.find_slab(id);
  EXPECT_GE(k, 0);
  return f.slabs[std::size_t(std::max(k, 0))].geometry.camera.point(s, t);
}

void expect_matches(const render::OrbitCamera& camera, const std::string& name) {
  const Rgba8 actual = light_field_image(camera, name);
  ASSERT_EQ(actual.width, kSize);
  const Rgba8 reference = reference_image(camera);
  double flip = 0;
  EXPECT_TRUE(flip_at_most(name, actual, reference, 0.1, &flip));
  // The comparison can fail: the same light-field image against the reference of a camera turned
  // by 3 degrees.
  render::OrbitCamera turned = camera;
  turned.azimuth_deg += 3.0;
  const double wrong = report_mean_flip(name + "-turned", actual, reference_image(turned));
  EXPECT_GT(wrong, flip);
  std::printf("%s: mean FLIP %.4f (turned camera: %.4f)\n", name.c_str(), flip, wrong);
}

// One test, one bake: ctest runs every test case in a process of its own, and the bake is the
// expensive part.
TEST(LightFieldImage, LightFieldRenderingMatchesDirectShadingFromThreeCameras) {
  const Baked& b = baked();
  ASSERT_EQ(b.field.grid, (lightfield::SlabGrid{kCameraRes, kCameraRes, kImageRes, kImageRes}));
  ASSERT_EQ(b.field.slabs.size(), 3u);
  // How much of the slabs' values came from the acquisition and how much was shaded directly
  // (points whose acquired bound exceeds --max-point-bound), for the report.
  if (b.stats.contains("resample")) std::printf("resample: %s\n", b.stats["resample"].dump().c_str());
  {
    SCOPED_TRACE("A: eye on the +z camera plane at the camera sample (8/15, 5/15)");
    const double s = 8.0 / (kCameraRes - 1), t = 5.0 / (kCameraRes - 1);
    expect_matches(camera_at(on_camera_plane({2, 1}, s, t)), "lightfield-teapot-at-sample");
  }
  {
    // s = t = 1/2 lies midway between nodes 7/15 and 8/15 on both axes: the lookup blends four layers.
    SCOPED_TRACE("B: eye on the +z camera plane between four camera samples (1/2, 1/2)");
    expect_matches(camera_at(on_camera_plane({2, 1}, 0.5, 0.5)), "lightfield-teapot-between-samples");
  }
  {
    SCOPED_TRACE("C: free orbit camera (azimuth 35, elevation 25, distance 3.2), slabs +x, +y, +z");
    render::OrbitCamera c;
    c.target = b.field.bounds.center();
    c.azimuth_deg = 35;
    c.elevation_deg = 25;
    c.distance = 3.2;
    expect_matches(c, "lightfield-teapot-orbit");
  }
}

}  // namespace
