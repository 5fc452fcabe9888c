// Under three light directions, the viewer's BRDF mode (headless, lavapipe, validation layer)
// shows bumpmap, wood, marble and plastic teapots and a brushed sphere close to a CPU reference
// that shades each pixel directly with the procedural shader under that light: mean LDR-FLIP
// (tests/render/flip.hpp) at most 0.08 over the object's pixels.
//
// Pipeline: `bake svbrdf --model M --shader S` (the real command with its defaults, so `--lobe
// auto` picks the lobe model: RenderMan's specular() for the four teapots, Ward for brushed;
// 128 x 128 maps, the uniform acquisition at 2 x 4 lights x 2 x 4 views, each sample the mean of
// the shader at the texel's 2 x 2 points; a few seconds each on 2 cores), then `viewer <bake>
// --headless --mode svbrdf --light AZ,EL` with one sample per pixel. The reference casts each
// pixel centre's ray against the bake's glTF copy (the same triangles the viewer draws), takes the
// hit's texture coordinates (s, t) and evaluates the shader there on the exact surface (point
// sample, with the maps' texel size as footprint, as the bake shaded) with the same camera position
// and lights: the manifest's ambient light and the distant light of --light. Both images are
// sRGB-encoded 8-bit like the viewer's PNGs.
//
// What can still differ: the maps' resolution (rings, veins and bumps reconstructed bilinearly
// from 128 x 128 texels: wood's diffuse rings alone measured 0.085 at 128 maps, 0.064 at 256,
// bake/svbrdf/README.md), the model where it is not exact (the fit error map says how much per
// texel), and the tessellation (the viewer's normal and tangent come from the glTF copy, the
// reference's from the exact surface; a one-colour diffuse wood measured 0.01).
//
// Knobs for measurements by hand (defaults are the test): SVBRDF_IMAGE_TEST_RES,
// SVBRDF_IMAGE_TEST_UNIFORM, SVBRDF_IMAGE_TEST_BAKE_ARGS (more `bake svbrdf` options, e.g.
// `--lobe ward`), SVBRDF_IMAGE_TEST_PARAMS (shader parameters as JSON, given to both the bake and
// the reference), SVBRDF_IMAGE_TEST_RELATIVE and SVBRDF_IMAGE_TEST_CUT_DEG (the fit weighting,
// fit_weights.hpp; default none), SVBRDF_IMAGE_TEST_REF_SS (N: the reference averages N x N rays
// per pixel, default 1).
#include "cpu_reference.hpp"
#include "flip.hpp"
#include "image_compare.hpp"
#include "reference_gltf.hpp"
#include "test_scenes.hpp"
#include "viewer_checks.hpp"

#include "scene/bake_object.hpp"
#include "shaders/evaluate.hpp"
#include "shaders/registry.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace {

namespace fs = std::filesystem;
using namespace reftest;

constexpr int kSize = 256;
constexpr double kMaxMeanFlip = 0.08;
// The bake: map resolution and uniform acquisition (N x 2N lights x N x 2N views per texel).
const char* const kMapRes = std::getenv("SVBRDF_IMAGE_TEST_RES") ? std::getenv("SVBRDF_IMAGE_TEST_RES") : "128";
const char* const kUniform = std::getenv("SVBRDF_IMAGE_TEST_UNIFORM") ? std::getenv("SVBRDF_IMAGE_TEST_UNIFORM") : "2";
// The fit's weighting (bake/svbrdf/fit_weights.hpp): relative-residual floor and cut angle (the
// bake's defaults: absolute residuals, every sample).
const char* const kRelative =
    std::getenv("SVBRDF_IMAGE_TEST_RELATIVE") ? std::getenv("SVBRDF_IMAGE_TEST_RELATIVE") : "0";
const char* const kCutDeg = std::getenv("SVBRDF_IMAGE_TEST_CUT_DEG") ? std::getenv("SVBRDF_IMAGE_TEST_CUT_DEG") : "90";
// Reference rays per pixel: N x N at the centres of a regular grid over the pixel, averaged.
const int kReferenceSamples =
    std::getenv("SVBRDF_IMAGE_TEST_REF_SS") ? std::atoi(std::getenv("SVBRDF_IMAGE_TEST_REF_SS")) : 1;
constexpr double kAmbient = 0.2;  // the single-object scene's ambient light (io::default_lights)

struct LightDir {
  double azimuth, elevation;
};

// The direction towards a light at (azimuth, elevation), the viewer's --light convention.
glm::dvec3 towards(const LightDir& l) {
  const double az = glm::radians(l.azimuth), el = glm::radians(l.elevation);
  return {std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az)};
}

// Shader parameters given to both the bake and the reference (measurements by hand; see the top).
nlohmann::json diagnostic_params() {
  const char* text = std::getenv("SVBRDF_IMAGE_TEST_PARAMS");
  return text ? nlohmann::json::parse(text) : nlohmann::json::object();
}

fs::path bake(const std::string& model, const std::string& shader) {
  const fs::path out = fresh_dir("svbrdf-" + model + "-" + shader);
  std::vector<std::string> argv{BAKE_EXECUTABLE, "svbrdf", "--model",   model,        "--shader",   shader,
                                "--res",         kMapRes,  "--uniform", kUniform,     "--relative", kRelative,
                                "--fit-cut-deg", kCutDeg,  "--out",     out.string(), "--quiet"};
  const nlohmann::json params = diagnostic_params();
  for (const auto& [name, value] : params.items()) {
    // Colours as r,g,b: CLI11 would read a bracketed JSON array as a list of values.
    std::string text = value.dump();
    if (value.is_array()) {
      text.clear();
      for (const auto& c : value) {
        if (!text.empty()) text += ',';
        text += c.dump();
      }
    }
    argv.insert(argv.end(), {"--param", name + "=" + text});
  }
  if (const char* extra = std::getenv("SVBRDF_IMAGE_TEST_BAKE_ARGS")) {  // for experiments by hand
    std::istringstream in(extra);
    for (std::string a; in >> a;) argv.push_back(a);
  }
  const ProcessResult r = run_process(argv);
  EXPECT_EQ(r.exit_code, 0) << r.describe();
  std::printf("%s", r.out.c_str());
  return out / (model + "-" + shader);
}

// Per pixel: the shader at the hit's (s, t) under ambient + one distant light.
render::Image reference(const std::vector<RefTriangle>& tris, const render::OrbitCamera& cam, const std::string& model,
                        const std::string& shader, const LightDir& light) {
  const RayCaster caster(tris);
  const std::shared_ptr<const surface::TextureSurface> surface = bake::make_builtin_surface(model);
  const shaders::Material material = shaders::make_material(shader, diagnostic_params());
  std::vector<shading::LightSpec> specs(2);
  specs[0].type = shading::LightType::Ambient;
  specs[0].intensity = kAmbient;
  specs[1].type = shading::LightType::Distant;
  const glm::dvec3 d = -towards(light);
  specs[1].direction = {d.x, d.y, d.z};
  const std::vector<shading::Light<double>> lights = shading::make_lights<double>(specs);
  const glm::dvec3 e = cam.eye();
  const shading::Vec3<double> eye(e.x, e.y, e.z);
  // Ci and Oi where a ray meets the teapot (zero where it misses).
  auto shade = [&](const render::Ray& ray) -> std::array<double, 4> {
    const std::vector<Hit> hits = caster.hits(ray);
    if (hits.empty()) return {0, 0, 0, 0};
    const RefTriangle& t = caster.triangle(hits.front().triangle);
    // Barycentric coordinates of the hit point.
    const glm::dvec3 p = ray.origin + hits.front().t * ray.direction;
    const glm::dvec3 e1 = t.p[1] - t.p[0], e2 = t.p[2] - t.p[0], q = p - t.p[0];
    const double d11 = glm::dot(e1, e1), d12 = glm::dot(e1, e2), d22 = glm::dot(e2, e2);
    const double q1 = glm::dot(q, e1), q2 = glm::dot(q, e2), det = d11 * d22 - d12 * d12;
    const double b1 = (d22 * q1 - d12 * q2) / det, b2 = (d11 * q2 - d12 * q1) / det;
    const glm::dvec2 uv = t.uv[0] + b1 * (t.uv[1] - t.uv[0]) + b2 * (t.uv[2] - t.uv[0]);
    const std::optional<surface::PieceId> piece = surface->piece_at(uv.x, uv.y);
    if (!piece) return {0, 0, 0, 0};  // in a gutter between charts: leave it empty (rare)
    // The footprint of the maps' texels, which the bake shaded with (as the texture and light-field
    // image tests do): marble's turbulence adds octaves down to the footprint, and each octave
    // raises its mean, so the footprint changes the colour, not only the detail.
    const double footprint = 1.0 / std::atof(kMapRes);
    const shaders::ShadeInput<double> in{uv.x, uv.y, footprint, footprint};
    const shading::Shaded<double> r =
        shaders::evaluate<double>(material, *surface, *piece, std::span<const shading::Light<double>>(lights), eye, in);
    return {r.Ci.r, r.Ci.g, r.Ci.b, r.Oi};
  };
  const int n = kReferenceSamples;
  render::Image img{kSize, kSize, 4, std::vector<float>(std::size_t(kSize) * kSize * 4, 0.0f)};
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      std::array<double, 4> sum{0, 0, 0, 0};
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
          const std::array<double, 4> c = shade(cam.ray(x + (i + 0.5) / n, y + (j + 0.5) / n, kSize, kSize));
          for (int k = 0; k < 4; ++k) sum[std::size_t(k)] += c[std::size_t(k)];
        }
      float* px = &img.pixels[(std::size_t(y) * kSize + x) * 4];
      for (int k = 0; k < 4; ++k) px[k] = float(sum[std::size_t(k)] / (n * n));
    }
  return img;
}

// Mean FLIP over the pixels where either image shows the teapot.
double object_flip(const Rgba8& actual, const Rgba8& ref, double* whole) {
  const FlipResult f = flip(ref, actual);
  std::vector<std::uint8_t> mask = alpha_mask(actual);
  const std::vector<std::uint8_t> mref = alpha_mask(ref);
  for (std::size_t i = 0; i < mask.size(); ++i) mask[i] = mask[i] || mref[i];
  *whole = f.mean;
  return f.flip.mean(&mask);
}

void compare(const std::string& model, const std::string& shader) {
  const fs::path out = bake(model, shader);
  ASSERT_TRUE(fs::exists(out / "manifest.json"));
  std::vector<RefTriangle> tris = reference_triangles(out / model / "svbrdf" / "model.gltf");
  const render::Bounds b = bounds_of(tris);
  render::OrbitCamera cam;
  cam.azimuth_deg = 35;
  cam.elevation_deg = 25;
  cam.target = b.centre();
  cam.distance = 0.85 * b.radius() / std::sin(glm::radians(cam.fov_y_deg) * 0.5);
  const LightDir lights[3] = {{65, 40}, {-20, 25}, {120, 60}};
  const fs::path images = fresh_dir("images");
  double worst = 0;
  for (const LightDir& l : lights) {
    const std::string name = "svbrdf-" + model + "-" + shader + "-light-" + std::to_string(int(l.azimuth)) + "-" +
                             std::to_string(int(l.elevation));
    auto args = camera_args(cam);
    args.insert(args.end(),
                {"--width", std::to_string(kSize), "--height", std::to_string(kSize), "--mode", "svbrdf", "--light",
                 numbers({l.azimuth, l.elevation}), "--samples", "1", "--background", "0,0,0,0"});
    const Rgba8 actual = headless(out, images / (name + ".png"), args);
    ASSERT_EQ(actual.width, kSize);
    const Rgba8 ref{kSize, kSize, encode_like_viewer(reference(tris, cam, model, shader, l))};
    double whole = 0;
    const double on_object = object_flip(actual, ref, &whole);
    std::printf("%s: mean FLIP %.4f over the object's pixels (%.4f over the whole image), PSNR %.2f dB\n", name.c_str(),
                on_object, whole, psnr_rgb(actual, ref));
    // Kept for people to look at, pass or fail.
    const fs::path compared = write_failure_images(name, actual, ref);
    EXPECT_LE(on_object, kMaxMeanFlip) << name << ": actual, reference, difference and FLIP images in " << compared;
    worst = std::max(worst, on_object);
    // The comparison can fail: the same rendering against the reference under another light.
    if (&l == &lights[0]) {
      const Rgba8 other{kSize, kSize, encode_like_viewer(reference(tris, cam, model, shader, lights[2]))};
      double w2 = 0;
      EXPECT_GT(object_flip(actual, other, &w2), on_object) << name;
    }
  }
  std::printf("%s %s: worst mean FLIP %.4f (bound %.2f)\n", shader.c_str(), model.c_str(), worst, kMaxMeanFlip);
}

TEST(BrdfImage, BumpmapTeapotUnderThreeLights) { compare("teapot", "bumpmap"); }
TEST(BrdfImage, WoodTeapotUnderThreeLights) { compare("teapot", "wood"); }
TEST(BrdfImage, MarbleTeapotUnderThreeLights) { compare("teapot", "marble"); }
TEST(BrdfImage, PlasticTeapotUnderThreeLights) { compare("teapot", "plastic"); }
// brushed is itself a Ward lobe: `--lobe auto` picks the Ward model for it.
TEST(BrdfImage, BrushedSphereUnderThreeLights) { compare("sphere", "brushed"); }

}  // namespace
