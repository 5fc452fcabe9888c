// The table of shaders and material construction.
#include "shaders/registry.hpp"

#include <stdexcept>

#include "shaders/all_shaders.hpp"

namespace shaders {

namespace {
template <class... Sh>
std::vector<ShaderInfo> infos_of(ShaderList<Sh...>) {
  return {make_shader_info<Sh>()...};
}
}  // namespace

std::span<const ShaderInfo> all_shaders() {
  static const std::vector<ShaderInfo> table = infos_of(AllShaders{});
  return table;
}

const ShaderInfo* find_shader(std::string_view name) {
  for (const auto& s : all_shaders())
    if (s.name == name) return &s;
  return nullptr;
}

Material make_material(std::string_view shader, const nlohmann::json& params,
                       const shading::Transform& shader_from_world) {
  const ShaderInfo* info = find_shader(shader);
  if (!info) {
    std::string list;
    for (const auto& s : all_shaders()) {
      if (!list.empty()) list += ", ";
      list += s.name;
    }
    throw std::invalid_argument("unknown shader '" + std::string(shader) + "' (known: " + list + ")");
  }
  require_object(info->name, params);
  nlohmann::json own = nlohmann::json::object();
  Color<double> Cs(1.0, 1.0, 1.0);
  double Os = 1.0;
  if (params.is_object()) {
    for (auto it = params.begin(); it != params.end(); ++it) {
      if (it.key() == "Cs")
        set_param(info->name, "Cs", it.value(), Cs);
      else if (it.key() == "Os")
        set_param(info->name, "Os", it.value(), Os);
      else
        own[it.key()] = it.value();
    }
  }
  if (Os < 0.0 || Os > 1.0) throw std::invalid_argument("shader '" + info->name + "': Os must be in [0, 1]");
  return Material(*info, info->make(own), Cs, Os, shader_from_world);
}

shading::Transform transform_from_json(const nlohmann::json& j) {
  if (!j.is_array() || (j.size() != 12 && j.size() != 16))
    throw std::invalid_argument("shader transform must be an array of 12 (3x4) or 16 (4x4) numbers, row-major");
  shading::Transform t;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) {
      const auto& v = j[r * 4 + c];
      if (!v.is_number()) throw std::invalid_argument("shader transform: entries must be numbers");
      t.m[r][c] = v.get<double>();
    }
  if (j.size() == 16 &&
      (j[12].get<double>() != 0 || j[13].get<double>() != 0 || j[14].get<double>() != 0 || j[15].get<double>() != 1))
    throw std::invalid_argument("shader transform: the last row of a 4x4 matrix must be 0 0 0 1");
  return t;
}

}  // namespace shaders
