#include "svbrdf/gltf_material.hpp"

#include "svbrdf/atomic_files.hpp"

#include <algorithm>
#include <cmath>

namespace svbrdf {

GltfTexel to_gltf(const WardParams &p) {
  GltfTexel g;
  double a_min = std::min(p.alpha_t, p.alpha_b), a_max = std::max(p.alpha_t, p.alpha_b);
  a_min = std::clamp(a_min, 0.0, 1.0);
  a_max = std::clamp(a_max, a_min, 1.0);
  g.roughness = std::sqrt(a_min);
  g.anisotropy_strength = a_min < 1.0 ? std::sqrt((a_max - a_min) / (1.0 - a_min)) : 0.0;
  g.anisotropy_angle = p.alpha_t >= p.alpha_b ? p.tangent_angle : p.tangent_angle + kPi / 2;
  g.specular_color = p.specular.cwiseMax(0.0).cwiseMin(1.0);
  double diffuse_weight = 1.0 - g.specular_color.maxCoeff();
  g.base_color = diffuse_weight > 0.0 ? Rgb((p.diffuse / diffuse_weight).cwiseMax(0.0).cwiseMin(1.0))
                                      : Rgb::Zero();
  g.normal = p.normal.normalized();
  return g;
}

std::pair<double, double> gltf_alphas(const GltfTexel &g) {
  double alpha = g.roughness * g.roughness;
  double s2 = g.anisotropy_strength * g.anisotropy_strength;
  return {alpha + s2 * (1.0 - alpha), alpha};
}

std::uint8_t encode_unorm8(double value) {
  double v = std::clamp(value, 0.0, 1.0);
  return static_cast<std::uint8_t>(std::lround(v * 255.0));
}

std::uint8_t encode_srgb8(double linear) {
  double v = std::clamp(linear, 0.0, 1.0);
  double s = v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055;
  return encode_unorm8(s);
}

void write_gltf_textures(const std::filesystem::path &folder, const SvbrdfMaps &maps) {
  std::size_t n = maps.params.size();
  if (n != static_cast<std::size_t>(maps.width) * static_cast<std::size_t>(maps.height) ||
      maps.opacity.size() != n)
    throw std::invalid_argument("write_gltf_textures: inconsistent maps");
  std::vector<std::uint8_t> base(4 * n), mr(3 * n), normal(3 * n), aniso(3 * n), spec(3 * n);
  for (std::size_t k = 0; k < n; ++k) {
    GltfTexel g = to_gltf(maps.params[k]);
    for (int c = 0; c < 3; ++c) {
      base[4 * k + c] = encode_srgb8(g.base_color[c]);
      spec[3 * k + c] = encode_srgb8(g.specular_color[c]);
      normal[3 * k + c] = encode_unorm8(g.normal[c] * 0.5 + 0.5);
    }
    base[4 * k + 3] = encode_unorm8(maps.opacity[k]);
    mr[3 * k + 0] = 0;
    mr[3 * k + 1] = encode_unorm8(g.roughness);
    mr[3 * k + 2] = 0;
    aniso[3 * k + 0] = encode_unorm8(std::cos(g.anisotropy_angle) * 0.5 + 0.5);
    aniso[3 * k + 1] = encode_unorm8(std::sin(g.anisotropy_angle) * 0.5 + 0.5);
    aniso[3 * k + 2] = encode_unorm8(g.anisotropy_strength);
  }
  AtomicFileSet files;
  int w = maps.width, h = maps.height;
  write_u8_image(files.stage(folder / GltfTextureFiles::base_color), w, h, 4, base);
  write_u8_image(files.stage(folder / GltfTextureFiles::metallic_roughness), w, h, 3, mr);
  write_u8_image(files.stage(folder / GltfTextureFiles::normal), w, h, 3, normal);
  write_u8_image(files.stage(folder / GltfTextureFiles::anisotropy), w, h, 3, aniso);
  write_u8_image(files.stage(folder / GltfTextureFiles::specular_color), w, h, 3, spec);
  files.commit();
}

nlohmann::json gltf_material(const std::string &name, const GltfTextureIndices &t, bool blend) {
  using nlohmann::json;
  json m;
  m["name"] = name;
  m["pbrMetallicRoughness"] = {{"baseColorTexture", {{"index", t.base_color}}},
                               {"metallicFactor", 0.0},
                               {"roughnessFactor", 1.0},
                               {"metallicRoughnessTexture", {{"index", t.metallic_roughness}}}};
  m["normalTexture"] = {{"index", t.normal}};
  m["alphaMode"] = blend ? "BLEND" : "OPAQUE";
  m["extensions"] = {
      {"KHR_materials_anisotropy",
       {{"anisotropyStrength", 1.0}, {"anisotropyRotation", 0.0}, {"anisotropyTexture", {{"index", t.anisotropy}}}}},
      {"KHR_materials_specular",
       {{"specularFactor", 1.0},
        {"specularColorFactor", {25.0, 25.0, 25.0}},
        {"specularColorTexture", {{"index", t.specular_color}}}}}};
  return m;
}

}  // namespace svbrdf
