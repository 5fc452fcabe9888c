// Parameter maps on disk (EXR through OpenImageIO), statistics, atomic replacement, and the glTF
// approximation with its textures.
#include "svbrdf/directions.hpp"
#include "svbrdf/gltf_material.hpp"
#include "svbrdf/maps.hpp"

#include "io/atomic_file.hpp"
#include "io/image_io.hpp"
#include "test_folder.hpp"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

#include <unistd.h>

namespace svbrdf {
namespace {

namespace fs = std::filesystem;

fs::path fresh_folder(const std::string& name) { return test_support::test_folder(name); }

std::set<std::string> listing(const fs::path& folder) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(folder)) names.insert(e.path().filename().string());
  return names;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

SvbrdfMaps random_maps(int w, int h, std::uint64_t seed) {
  Random r(seed);
  SvbrdfMaps m(w, h);
  for (std::size_t k = 0; k < m.params.size(); ++k) {
    if (r.uniform() < 0.25) continue;  // outside the charts
    BrdfParams& p = m.params[k];
    p.lobe = r.uniform() < 0.5 ? LobeModel::Ward : LobeModel::RenderMan;  // both models round-trip
    for (int c = 0; c < 3; ++c) {
      p.specular[c] = 0.5 * r.uniform();
      p.diffuse[c] = (1 - p.specular[c]) * r.uniform();
      m.ambient[k][c] = r.uniform();
    }
    p.alpha_t = 0.01 + r.uniform();
    p.alpha_b = 0.01 + r.uniform();
    p.tangent_angle = (r.uniform() - 0.5) * kPi / 2;
    p.normal = Vec3(r.uniform() - 0.5, r.uniform() - 0.5, 1.0).normalized();
    m.opacity[k] = static_cast<float>(r.uniform());
    m.fit_error[k] = static_cast<float>(0.1 * r.uniform());
    m.covered[k] = 1;
  }
  return m;
}

TEST(SvbrdfMaps, WriteReadRoundTrip) {
  fs::path folder = fresh_folder("roundtrip");
  SvbrdfMaps m = random_maps(17, 9, 4);
  write_svbrdf_maps(folder, m, map_statistics(m));
  EXPECT_EQ(listing(folder), (std::set<std::string>{"ambient.exr", "diffuse.exr", "fit_error.exr", "lobe.exr",
                                                    "normal.exr", "specular.exr", "stats.json"}));
  SvbrdfMaps back = read_svbrdf_maps(folder);
  ASSERT_EQ(back.width, 17);
  ASSERT_EQ(back.height, 9);
  for (std::size_t k = 0; k < m.params.size(); ++k) {
    const BrdfParams &a = m.params[k], &b = back.params[k];
    auto same = [](double x, double y) { return static_cast<float>(x) == static_cast<float>(y); };
    for (int c = 0; c < 3; ++c) {
      ASSERT_TRUE(same(a.diffuse[c], b.diffuse[c])) << k;
      ASSERT_TRUE(same(a.specular[c], b.specular[c])) << k;
      ASSERT_TRUE(same(a.normal[c], b.normal[c])) << k;
      ASSERT_TRUE(same(m.ambient[k][c], back.ambient[k][c])) << k;
    }
    ASSERT_TRUE(same(a.alpha_t, b.alpha_t) && same(a.alpha_b, b.alpha_b)) << k;
    ASSERT_TRUE(same(a.tangent_angle, b.tangent_angle)) << k;
    ASSERT_EQ(a.lobe, b.lobe) << k;
    ASSERT_EQ(m.covered[k], back.covered[k]) << k;
    ASSERT_EQ(m.opacity[k], back.opacity[k]) << k;
    ASSERT_EQ(m.covered[k] ? m.fit_error[k] : 0.0f, back.fit_error[k]) << k;
  }
}

TEST(SvbrdfMaps, FilesHaveTheDocumentedChannels) {
  fs::path folder = fresh_folder("channels");
  SvbrdfMaps m = random_maps(4, 3, 5);
  write_svbrdf_maps(folder, m, map_statistics(m));
  struct Expect {
    const char* file;
    std::vector<std::string> channels;
  };
  for (const Expect& e : {Expect{"diffuse.exr", {"R", "G", "B", "A"}}, Expect{"specular.exr", {"R", "G", "B"}},
                          Expect{"lobe.exr", {"R", "G", "B", "A"}}, Expect{"normal.exr", {"R", "G", "B"}},
                          Expect{"ambient.exr", {"R", "G", "B", "A"}}, Expect{"fit_error.exr", {"Y"}}}) {
    auto in = OIIO::ImageInput::open((folder / e.file).string());
    ASSERT_TRUE(in) << e.file;
    EXPECT_EQ(in->spec().channelnames, e.channels) << e.file;
    EXPECT_EQ(in->spec().format, OIIO::TypeDesc::FLOAT) << e.file;
    EXPECT_EQ(in->spec().width, 4);
    EXPECT_EQ(in->spec().height, 3);
  }
  // Row 0 is the top row: texel (i, j) = (2, 0) is pixel (2, 0) of the file.
  io::Image lobe = io::read_image(folder / "lobe.exr");
  EXPECT_EQ(lobe.pixels[4 * 2 + 0], static_cast<float>(m.params[m.index(2, 0)].alpha_t));
  EXPECT_EQ(lobe.pixels[4 * 2 + 3], static_cast<float>(static_cast<int>(m.params[m.index(2, 0)].lobe)));
}

TEST(SvbrdfMaps, StatisticsDescribeTheMaps) {
  SvbrdfMaps m(4, 1);
  const float errors[] = {0.1f, 0.3f, 0.2f, 0.9f};
  for (int i = 0; i < 3; ++i) {  // texel 3 stays outside the charts
    m.covered[i] = 1;
    m.fit_error[i] = errors[i];
    m.params[i].diffuse = Rgb::Constant(0.1 * (i + 1));
    m.params[i].specular = Rgb::Constant(0.2);
    m.params[i].alpha_t = 0.05 * (i + 1);
    m.params[i].alpha_b = 0.5;
  }
  m.fit_error[3] = errors[3];
  nlohmann::json s = map_statistics(m);
  EXPECT_EQ(s["format"], "shadebake-svbrdf");
  EXPECT_EQ(s["version"], 2);
  EXPECT_EQ(s["lobes"]["ward"], 3);  // the covered texels' models
  EXPECT_EQ(s["lobes"]["renderman"], 0);
  EXPECT_EQ(s["resolution"], nlohmann::json::array({4, 1}));
  EXPECT_EQ(s["texels"]["covered"], 3);
  EXPECT_EQ(s["texels"]["total"], 4);
  EXPECT_NEAR(s["fit_error"]["mean"].get<double>(), 0.2, 1e-7);
  EXPECT_NEAR(s["fit_error"]["median"].get<double>(), 0.2, 1e-7);
  EXPECT_NEAR(s["fit_error"]["max"].get<double>(), 0.3, 1e-7);
  EXPECT_NEAR(s["fit_error"]["p95"].get<double>(), 0.29, 1e-6);
  EXPECT_NEAR(s["parameters"]["alpha_min"].get<double>(), 0.05, 1e-12);
  EXPECT_NEAR(s["parameters"]["rho_d_plus_rho_s_max"].get<double>(), 0.5, 1e-12);
  EXPECT_EQ(s["files"]["lobe"], "lobe.exr");
}

TEST(SvbrdfMaps, FailedWriteLeavesOldFilesUntouched) {
  fs::path folder = fresh_folder("atomic");
  SvbrdfMaps old_maps = random_maps(6, 5, 1);
  write_svbrdf_maps(folder, old_maps, map_statistics(old_maps));
  std::set<std::string> before = listing(folder);
  std::string old_diffuse = slurp(folder / "diffuse.exr"), old_stats = slurp(folder / "stats.json");

  // Inconsistent maps are refused before anything is written.
  SvbrdfMaps broken = random_maps(6, 5, 2);
  broken.fit_error.pop_back();
  EXPECT_THROW(write_svbrdf_maps(folder, broken, nlohmann::json::object()), std::invalid_argument);

  // A failure after six of the seven files were written: statistics that cannot be written as
  // JSON (a string that is not UTF-8). The six finished temporaries must be removed, the old
  // outputs kept.
  SvbrdfMaps new_maps = random_maps(6, 5, 3);
  nlohmann::json unwritable = map_statistics(new_maps);
  unwritable["note"] = std::string("\xff\xfe");
  EXPECT_ANY_THROW(write_svbrdf_maps(folder, new_maps, unwritable));
  EXPECT_EQ(listing(folder), before);
  EXPECT_EQ(slurp(folder / "diffuse.exr"), old_diffuse);
  EXPECT_EQ(slurp(folder / "stats.json"), old_stats);

  // And a good write replaces them.
  write_svbrdf_maps(folder, new_maps, map_statistics(new_maps));
  EXPECT_NE(slurp(folder / "diffuse.exr"), old_diffuse);
  EXPECT_EQ(listing(folder), before);
}

TEST(SvbrdfMaps, ReadingRejectsWrongFiles) {
  fs::path folder = fresh_folder("wrong");
  EXPECT_THROW(read_svbrdf_maps(folder), std::runtime_error);  // nothing there
  SvbrdfMaps m = random_maps(3, 3, 6);
  write_svbrdf_maps(folder, m, map_statistics(m));
  // A lobe map with the wrong size.
  auto constant = [](int w, int h, int c) {
    io::Image image(w, h, c);
    std::fill(image.pixels.begin(), image.pixels.end(), 0.5f);
    return image;
  };
  io::write_exr(folder / "lobe.exr", constant(2, 3, 3));
  try {
    read_svbrdf_maps(folder);
    FAIL() << "a wrong-sized lobe map was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("lobe.exr"), std::string::npos) << e.what();
  }
  // A specular map with one channel.
  io::write_exr(folder / "lobe.exr", constant(3, 3, 3));
  io::write_exr(folder / "specular.exr", constant(3, 3, 1));
  EXPECT_THROW(read_svbrdf_maps(folder), std::runtime_error);
}

TEST(GltfMapping, RoughnessAndAnisotropyReproduceTheWardPair) {
  Random r(8);
  for (int i = 0; i < 1000; ++i) {
    BrdfParams p;
    p.alpha_t = kMinRoughness + (kMaxRoughness - kMinRoughness) * r.uniform();
    p.alpha_b = kMinRoughness + (kMaxRoughness - kMinRoughness) * r.uniform();
    p.tangent_angle = (r.uniform() - 0.5) * kPi / 2;
    GltfTexel g = to_gltf(p);
    auto [along, across] = gltf_alphas(g);
    EXPECT_NEAR(along, std::max(p.alpha_t, p.alpha_b), 1e-12);
    EXPECT_NEAR(across, std::min(p.alpha_t, p.alpha_b), 1e-12);
    EXPECT_GE(g.anisotropy_strength, 0.0);
    EXPECT_LE(g.anisotropy_strength, 1.0);
    // The anisotropy direction is the Ward axis with the larger roughness.
    double expected = p.alpha_t >= p.alpha_b ? p.tangent_angle : p.tangent_angle + kPi / 2;
    EXPECT_NEAR(g.anisotropy_angle, expected, 1e-15);
  }
  BrdfParams iso;
  iso.alpha_t = iso.alpha_b = 0.09;
  GltfTexel g = to_gltf(iso);
  EXPECT_NEAR(g.roughness, 0.3, 1e-12);
  EXPECT_EQ(g.anisotropy_strength, 0.0);
}

TEST(GltfMapping, ColoursAndNormal) {
  BrdfParams p;
  p.diffuse = Rgb(0.4, 0.2, 0.1);
  p.specular = Rgb(0.2, 0.5, 0.3);
  p.normal = Vec3(0.2, -0.1, 1.0);
  GltfTexel g = to_gltf(p);
  EXPECT_NEAR((g.specular_color - p.specular).abs().maxCoeff(), 0.0, 0.0);
  // glTF scales the diffuse base by 1 - max F0 = 0.5.
  EXPECT_NEAR((g.base_color - Rgb(0.8, 0.4, 0.2)).abs().maxCoeff(), 0.0, 1e-15);
  EXPECT_NEAR((g.normal - p.normal.normalized()).norm(), 0.0, 1e-15);
  p.diffuse = Rgb(0.9, 0.0, 0.0);
  p.specular = Rgb(0.1, 0.9, 0.0);
  EXPECT_EQ(to_gltf(p).base_color[0], 1.0);  // clamped
}

TEST(GltfMapping, Encodings) {
  EXPECT_EQ(encode_srgb8(0.0), 0);
  EXPECT_EQ(encode_srgb8(1.0), 255);
  EXPECT_EQ(encode_srgb8(0.5), 188);       // 1.055 * 0.5^(1/2.4) - 0.055 = 0.7354
  EXPECT_EQ(encode_srgb8(0.0031308), 10);  // the linear segment's end: 0.04045
  EXPECT_EQ(encode_srgb8(-1.0), 0);
  EXPECT_EQ(encode_unorm8(0.5), 128);
  EXPECT_EQ(encode_unorm8(2.0), 255);
}

TEST(GltfMapping, MaterialJson) {
  GltfTextureIndices t{5, 6, 7, 8, 9};
  nlohmann::json m = gltf_material("brushed", t, false);
  EXPECT_EQ(m["name"], "brushed");
  EXPECT_EQ(m["alphaMode"], "OPAQUE");
  EXPECT_EQ(m["pbrMetallicRoughness"]["baseColorTexture"]["index"], 5);
  EXPECT_EQ(m["pbrMetallicRoughness"]["metallicFactor"], 0.0);
  EXPECT_EQ(m["pbrMetallicRoughness"]["metallicRoughnessTexture"]["index"], 6);
  EXPECT_EQ(m["normalTexture"]["index"], 7);
  EXPECT_EQ(m["extensions"]["KHR_materials_anisotropy"]["anisotropyTexture"]["index"], 8);
  EXPECT_EQ(m["extensions"]["KHR_materials_anisotropy"]["anisotropyStrength"], 1.0);
  EXPECT_EQ(m["extensions"]["KHR_materials_specular"]["specularColorTexture"]["index"], 9);
  // 0.04 (glTF's F0 at ior 1.5) * 25 = 1: the texture holds F0 itself.
  EXPECT_EQ(m["extensions"]["KHR_materials_specular"]["specularColorFactor"],
            nlohmann::json::array({25.0, 25.0, 25.0}));
  EXPECT_EQ(gltf_material("x", t, true)["alphaMode"], "BLEND");
}

TEST(GltfMapping, TexturesHoldTheEncodedTexels) {
  fs::path folder = fresh_folder("gltf");
  SvbrdfMaps m = random_maps(5, 4, 9);
  write_gltf_textures(folder, m);
  EXPECT_EQ(listing(folder),
            (std::set<std::string>{"gltf_anisotropy.png", "gltf_base_color.png", "gltf_metallic_roughness.png",
                                   "gltf_normal.png", "gltf_specular_color.png"}));
  auto read8 = [&](const char* name, int channels) {
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);  // read alpha as stored (straight)
    auto in = OIIO::ImageInput::open((folder / name).string(), &config);
    EXPECT_TRUE(in) << name;
    EXPECT_EQ(in->spec().nchannels, channels) << name;
    EXPECT_EQ(in->spec().width, 5);
    std::vector<std::uint8_t> px(5 * 4 * channels);
    in->read_image(0, 0, 0, channels, OIIO::TypeDesc::UINT8, px.data());
    return px;
  };
  std::vector<std::uint8_t> base = read8("gltf_base_color.png", 4), mr = read8("gltf_metallic_roughness.png", 3),
                            aniso = read8("gltf_anisotropy.png", 3), spec = read8("gltf_specular_color.png", 3),
                            normal = read8("gltf_normal.png", 3);
  for (std::size_t k = 0; k < m.params.size(); ++k) {
    GltfTexel g = to_gltf(m.params[k]);
    ASSERT_EQ(base[4 * k + 0], encode_srgb8(g.base_color[0])) << k;
    ASSERT_EQ(base[4 * k + 3], encode_unorm8(m.opacity[k])) << k;
    ASSERT_EQ(mr[3 * k + 1], encode_unorm8(g.roughness)) << k;
    ASSERT_EQ(mr[3 * k + 2], 0) << k;
    ASSERT_EQ(aniso[3 * k + 0], encode_unorm8(std::cos(g.anisotropy_angle) * 0.5 + 0.5)) << k;
    ASSERT_EQ(aniso[3 * k + 2], encode_unorm8(g.anisotropy_strength)) << k;
    ASSERT_EQ(spec[3 * k + 1], encode_srgb8(g.specular_color[1])) << k;
    ASSERT_EQ(normal[3 * k + 2], encode_unorm8(g.normal[2] * 0.5 + 0.5)) << k;
  }
}

}  // namespace
}  // namespace svbrdf
