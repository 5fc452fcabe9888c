#include "svbrdf/gltf_material.hpp"
#include "io/atomic_file.hpp"

#include "io/colour.hpp"
#include "io/image_io.hpp"

#include <algorithm>
#include <cmath>

namespace svbrdf {

GltfTexel to_gltf(const BrdfParams& p) {
  GltfTexel g;
  double a_min = std::min(p.alpha_t, p.alpha_b), a_max = std::max(p.alpha_t, p.alpha_b);
  if (p.lobe == LobeModel::RenderMan) {
    // The usual match of a Blinn-Phong exponent e to a microfacet width: alpha = sqrt(2 / (e + 2)).
    a_min = a_max = std::sqrt(2.0 / (1.0 / std::max(p.alpha_t, 1e-6) + 2.0));
  }
  a_min = std::clamp(a_min, 0.0, 1.0);
  a_max = std::clamp(a_max, a_min, 1.0);
  g.roughness = std::sqrt(a_min);
  g.anisotropy_strength = a_min < 1.0 ? std::sqrt((a_max - a_min) / (1.0 - a_min)) : 0.0;
  g.anisotropy_angle = p.alpha_t >= p.alpha_b ? p.tangent_angle : p.tangent_angle + kPi / 2;
  g.specular_color = p.specular.cwiseMax(0.0).cwiseMin(1.0);
  double diffuse_weight = 1.0 - g.specular_color.maxCoeff();
  g.base_color = diffuse_weight > 0.0 ? Rgb((p.diffuse / diffuse_weight).cwiseMax(0.0).cwiseMin(1.0)) : Rgb::Zero();
  g.normal = p.normal.normalized();
  return g;
}

std::pair<double, double> gltf_alphas(const GltfTexel& g) {
  double alpha = g.roughness * g.roughness;
  double s2 = g.anisotropy_strength * g.anisotropy_strength;
  return {alpha + s2 * (1.0 - alpha), alpha};
}

std::uint8_t encode_unorm8(double value) { return io::to8bit(value); }

std::uint8_t encode_srgb8(double linear) { return io::to8bit(io::srgb_from_linear(linear)); }

void write_gltf_textures(const std::filesystem::path& folder, const SvbrdfMaps& maps) {
  std::size_t n = maps.params.size();
  if (n != static_cast<std::size_t>(maps.width) * static_cast<std::size_t>(maps.height) || maps.opacity.size() != n)
    throw std::invalid_argument("write_gltf_textures: inconsistent maps");
  const int w = maps.width, h = maps.height;
  io::Image8 base(w, h, 4), mr(w, h, 3), normal(w, h, 3), aniso(w, h, 3), spec(w, h, 3);
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      std::size_t k = maps.index(i, j);
      GltfTexel g = to_gltf(maps.params[k]);
      for (int c = 0; c < 3; ++c) {
        base.at(i, j, c) = encode_srgb8(g.base_color[c]);
        spec.at(i, j, c) = encode_srgb8(g.specular_color[c]);
        normal.at(i, j, c) = encode_unorm8(g.normal[c] * 0.5 + 0.5);
      }
      base.at(i, j, 3) = encode_unorm8(maps.opacity[k]);
      mr.at(i, j, 0) = 0;
      mr.at(i, j, 1) = encode_unorm8(g.roughness);
      mr.at(i, j, 2) = 0;
      aniso.at(i, j, 0) = encode_unorm8(std::cos(g.anisotropy_angle) * 0.5 + 0.5);
      aniso.at(i, j, 1) = encode_unorm8(std::sin(g.anisotropy_angle) * 0.5 + 0.5);
      aniso.at(i, j, 2) = encode_unorm8(g.anisotropy_strength);
    }
  io::AtomicFileSet files;
  io::write_png(files.stage(folder / GltfTextureFiles::base_color), base);
  io::write_png(files.stage(folder / GltfTextureFiles::metallic_roughness), mr);
  io::write_png(files.stage(folder / GltfTextureFiles::normal), normal);
  io::write_png(files.stage(folder / GltfTextureFiles::anisotropy), aniso);
  io::write_png(files.stage(folder / GltfTextureFiles::specular_color), spec);
  files.commit();
}

nlohmann::json gltf_material(const std::string& name, const GltfTextureIndices& t, bool blend) {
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
