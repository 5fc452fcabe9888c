// What the user sees in texture mode against the procedural shader itself: the demo scene's marble
// teapot and wood sphere, baked by `bake auto` (textures only: --no-lightfield --no-svbrdf), drawn by
// the viewer's texture mode headless on lavapipe under the validation layer from the demo's camera,
// against a CPU reference that ray-casts the same meshes (the glTF copies' tessellation) and shades
// each hit directly with the shader in double precision, on the true surface at the texture
// coordinates the viewer looks up there, 4 x 4 rays per object pixel. (The light-field image test
// shades the tessellated mesh itself, which its light field is acquired on; a texture is baked on
// the true surface, and the wood rings move by a good part of their period between the two.) Mean FLIP <= 0.05 over the image and over the objects' pixels. The texture holds the shading for the scene camera's eye
// (specular included), so the comparison is from that camera; a camera turned by 3 degrees is the
// control that the comparison can fail.
// On failure: actual, reference, difference and FLIP images in <build>/test-output/<case>/.
#include "test_folder.hpp"
#include "test_scenes.hpp"
#include "flip.hpp"
#include "image_compare.hpp"
#include "viewer_checks.hpp"

#include "io/scene.hpp"
#include "lightfield/bvh.hpp"
#include "lightfield/resample.hpp"
#include "lightfield/shading_scene.hpp"
#include "render/camera.hpp"
#include "render/image.hpp"
#include "scene/bake_object.hpp"
#include "scene/shader_evaluator.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <fstream>

namespace {

namespace fs = std::filesystem;
using namespace reftest;

const fs::path kDemo = fs::path(SHADEBAKE_SOURCE_DIR) / "assets" / "scenes" / "demo.json";
#ifdef SHADEBAKE_SANITIZE
// Sanitizer builds (bake about 30 times slower): textures of 128 x 128 refined with at most 16 area
// samples per texel (the demo scene's bake settings changed in a copy of it) and a smaller image;
// the same bounds.
constexpr int kWidth = 320, kHeight = 180;
constexpr int kTextureRes = 128, kTexelBudget = 16;
#else
constexpr int kWidth = 640, kHeight = 360;        // the demo viewport's aspect
constexpr int kTextureRes = 0, kTexelBudget = 0;  // the scene's
#endif
constexpr int kMeshResolution = 16;  // `bake texture`'s default tessellation of the glTF copy
const glm::dvec4 kBackground{0.05, 0.05, 0.06, 1.0};

const fs::path& baked() {
  static const fs::path folder = [] {
    const fs::path out = fresh_dir("texture-demo");
    fs::path scene = kDemo;
    if (kTextureRes > 0) {
      nlohmann::json j = nlohmann::json::parse(std::ifstream(kDemo));
      j["bake"]["resolution"] = kTextureRes;
      j["bake"]["texel_budget"] = kTexelBudget;
      scene = out / "demo.json";
      std::ofstream(scene) << j.dump(2);
    }
    const ProcessResult p = run_process({BAKE_EXECUTABLE, "auto", scene.string(), "--only", "teapot", "--only",
                                         "sphere", "--no-lightfield", "--no-svbrdf", "--out", out.string(), "--quiet"});
    EXPECT_EQ(p.exit_code, 0) << p.describe();
    return out / "demo";
  }();
  return folder;
}

struct Shaded {
  std::unique_ptr<bake::BakeObject> object;
  lightfield::ShadingScene scene;  // the glTF copy's triangles, to cast rays against
  std::unique_ptr<lightfield::Bvh> bvh;
  std::unique_ptr<bake::ShaderPointFunction> shader;  // the shader on the true surface at (s, t)
};

// Each object as `bake texture` wrote it (the same tessellation) for the rays, and its shader on the
// true surface at the texture coordinates the viewer looks up there (the function the texture
// holds the box filter of), with the footprint of the texture the bake chose.
const std::vector<Shaded>& objects() {
  static const std::vector<Shaded> all = [] {
    std::vector<Shaded> r;
    const io::Scene scene = io::read_scene(kDemo);
    for (const io::Model& m : scene.models) {
      if (m.name != "teapot" && m.name != "sphere") continue;
      Shaded s;
      s.object = std::make_unique<bake::BakeObject>(bake::make_bake_object(scene, m));
      std::ifstream in(baked() / m.name / "texture" / "stats.json");
      const nlohmann::json stats = nlohmann::json::parse(in);
      const bake::BakeObject& object = *s.object;
      s.scene =
          lightfield::make_shading_scene(object.surface->tessellate(kMeshResolution), object.material, object.lights);
      s.bvh = std::make_unique<lightfield::Bvh>(s.scene.mesh);
      s.shader = std::make_unique<bake::ShaderPointFunction>(object, 1.0 / stats["resolution"][0].get<double>(),
                                                             1.0 / stats["resolution"][1].get<double>());
      r.push_back(std::move(s));
    }
    return r;
  }();
  return all;
}

// The nearest hit over both objects along a ray: the object's index, or -1.
int nearest_hit(const render::Ray& r, lightfield::SurfaceHit& hit) {
  int found = -1;
  double nearest = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < objects().size(); ++k)
    if (const auto h = objects()[k].bvh->intersect(lightfield::Ray{r.origin, r.direction}); h && h->t < nearest) {
      nearest = h->t;
      hit = *h;
      found = static_cast<int>(k);
    }
  return found;
}

// Per pixel, the object its centre ray hits (as the rasteriser decides coverage at the pixel
// centre, without multisampling), its colour the mean of the shader over 4 x 4 rays in the pixel
// that hit the same object: the texture shows the box-filtered shader, so the reference is
// filtered over the pixel too (one ray per pixel would compare the texture with aliasing).
// Background elsewhere; both materials are opaque. `covered` (if given): the object pixels.
Rgba8 reference_image(const render::OrbitCamera& camera, std::vector<std::uint8_t>* covered = nullptr) {
  constexpr int kRays = 4;
  render::Image img;
  img.width = kWidth;
  img.height = kHeight;
  img.channels = 4;
  img.pixels.assign(std::size_t(kWidth) * kHeight * 4, 0.0f);
  if (covered) covered->assign(std::size_t(kWidth) * kHeight, 0);
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      glm::dvec4 c = kBackground;
      lightfield::SurfaceHit hit;
      const int object = nearest_hit(camera.ray(x + 0.5, y + 0.5, kWidth, kHeight), hit);
      if (object >= 0) {
        glm::dvec3 sum(0.0);
        int n = 0;
        for (int j = 0; j < kRays; ++j)
          for (int i = 0; i < kRays; ++i) {
            const render::Ray r = camera.ray(x + (i + 0.5) / kRays, y + (j + 0.5) / kRays, kWidth, kHeight);
            if (nearest_hit(r, hit) != object) continue;
            std::array<double, sample::kMaxAxes> st{hit.texcoord.x, hit.texcoord.y};
            std::array<double, sample::kMaxChannels> v{};
            if (!objects()[std::size_t(object)].shader->evaluate(st, v) || !(v[3] > 0.0)) continue;
            sum += glm::dvec3(v[0], v[1], v[2]) / v[3], ++n;
          }
        if (n > 0) c = glm::dvec4(sum / double(n), 1.0);
        if (covered) (*covered)[std::size_t(y) * kWidth + std::size_t(x)] = 1;
      }
      for (int k = 0; k < 4; ++k) img.at(x, y, k) = float(c[k]);
    }
  return Rgba8{kWidth, kHeight, encode_like_viewer(img)};
}

// The demo scene's camera as an orbit camera.
render::OrbitCamera demo_camera() {
  const io::Scene scene = io::read_scene(kDemo);
  render::OrbitCamera c;
  c.target = glm::dvec3(scene.camera.target[0], scene.camera.target[1], scene.camera.target[2]);
  c.fov_y_deg = scene.camera.fov_y_deg;
  c.look_from(glm::dvec3(scene.camera.eye[0], scene.camera.eye[1], scene.camera.eye[2]));
  return c;
}

TEST(TextureMode, MatchesDirectShadingOfTheProceduralShaders) {
  const render::OrbitCamera camera = demo_camera();
  std::vector<std::string> args = camera_args(camera);
  args.insert(args.end(), {"--mode", "texture", "--width", std::to_string(kWidth), "--height", std::to_string(kHeight),
                           "--samples", "1", "--background", "0.05,0.05,0.06,1"});
  const Rgba8 actual = headless(baked(), test_support::test_case_folder() / "texture-demo.png", args);
  ASSERT_EQ(actual.width, kWidth);
  std::vector<std::uint8_t> covered;
  const Rgba8 reference = reference_image(camera, &covered);
  double flip = 0;
  EXPECT_TRUE(flip_at_most("texture-demo", actual, reference, 0.05, &flip));
  // Most of the frame is background: the mean over the objects' pixels alone must hold too.
  const double on_objects = reftest::flip(reference, actual).flip.mean(&covered);
  std::printf("texture-demo: mean FLIP over the %zu pixels of the objects %.4f\n", count(covered), on_objects);
  EXPECT_LE(on_objects, 0.05) << "images in " << write_failure_images("texture-demo-objects", actual, reference);
  EXPECT_GT(count(covered), std::size_t(kWidth) * kHeight / 20);
  render::OrbitCamera turned = camera;
  turned.azimuth_deg += 3.0;
  const double wrong = report_mean_flip("texture-demo-turned", actual, reference_image(turned));
  EXPECT_GT(wrong, flip);
  std::printf("texture mode against direct shading: mean FLIP %.4f (turned camera: %.4f)\n", flip, wrong);
}

}  // namespace
