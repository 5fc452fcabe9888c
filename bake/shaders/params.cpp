// Parameter parsing shared by all shaders.
#include <cmath>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "shaders/shader.hpp"

namespace shaders {

std::string inputs_to_string(Inputs inputs) {
  static const std::pair<Input, const char*> names[] = {{kPosition, "position"}, {kNormal, "normal"},
                                                        {kTexcoord, "texcoord"}, {kFootprint, "footprint"},
                                                        {kView, "view"},         {kLights, "lights"}};
  std::string out;
  for (const auto& [bit, name] : names)
    if (inputs & bit) {
      if (!out.empty()) out += "|";
      out += name;
    }
  return out.empty() ? "none" : out;
}

namespace {
double finite_number(const std::string& shader, const std::string& name, const nlohmann::json& v) {
  if (!v.is_number())
    throw std::invalid_argument("shader '" + shader + "': parameter '" + name + "' must be a number, got " + v.dump());
  double d = v.get<double>();
  if (!std::isfinite(d)) throw std::invalid_argument("shader '" + shader + "': parameter '" + name + "' is not finite");
  return d;
}
}  // namespace

void set_param(const std::string& shader, const std::string& name, const nlohmann::json& value, double& out) {
  out = finite_number(shader, name, value);
}

void set_param(const std::string& shader, const std::string& name, const nlohmann::json& value, Color<double>& out) {
  if (value.is_number()) {
    out = Color<double>(finite_number(shader, name, value));
    return;
  }
  if (!value.is_array() || value.size() != 3)
    throw std::invalid_argument("shader '" + shader + "': colour parameter '" + name +
                                "' must be a number or [r, g, b], got " + value.dump());
  for (int i = 0; i < 3; ++i) out[i] = finite_number(shader, name, value[i]);
}

void unknown_param(const std::string& shader, const std::string& name, const std::vector<ParamInfo>& known) {
  std::string list;
  for (const auto& p : known) {
    if (!list.empty()) list += ", ";
    list += p.name;
  }
  throw std::invalid_argument("shader '" + shader + "': unknown parameter '" + name + "' (known: " + list +
                              ", Cs, Os)");
}

void require_object(const std::string& shader, const nlohmann::json& params) {
  if (!params.is_object() && !params.is_null())
    throw std::invalid_argument("shader '" + shader + "': parameters must be a JSON object, got " + params.dump());
}

std::vector<std::string> json_keys(const nlohmann::json& params) {
  std::vector<std::string> keys;
  if (params.is_object())
    for (auto it = params.begin(); it != params.end(); ++it) keys.push_back(it.key());
  return keys;
}

const nlohmann::json* json_find(const nlohmann::json& params, const std::string& key) {
  if (!params.is_object()) return nullptr;
  auto it = params.find(key);
  return it == params.end() ? nullptr : &*it;
}

}  // namespace shaders
