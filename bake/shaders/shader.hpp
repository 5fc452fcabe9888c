#pragma once
// What every shader is: a struct with named parameters (with defaults), the set of inputs it
// reads, and a function template shade<S>(globals) written once over the number type S.
//
// The registry (registry.hpp) turns a shader name plus a JSON-like parameter map into a Material;
// a Material evaluates with any of the library's number types through ShaderInstance's virtual
// functions (one per type, instantiated in the shader's own .cpp file).

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "shading/globals.hpp"
#include "shading/number_types.hpp"
#include "surface/texture_surface.hpp"

namespace shaders {

using shading::Color;
using shading::Shaded;
using shading::ShadingGlobals;
using shading::Vec3;

// Inputs a shader may depend on; the baker skips what a shader does not read.
enum Input : uint32_t {
  kPosition = 1u << 0,   // P (world or shader space), including I = P - E for point lights
  kNormal = 1u << 1,     // N, Ng
  kTexcoord = 1u << 2,   // s, t, u, v
  kFootprint = 1u << 3,  // du, dv (the size of the area sampled)
  kView = 1u << 4,       // I / the eye or view direction
  kLights = 1u << 5,     // the light sources
};
using Inputs = uint32_t;
// Which derivatives of P and N a shader reads (surface::Derivatives; the surfaces skip the rest).
using surface::Derivatives;
std::string inputs_to_string(Inputs inputs);  // e.g. "position|normal|view|lights"

struct ParamInfo {
  std::string name;
  bool is_color = false;
  Color<double> default_value;  // a float parameter uses r
};

// A shader with its parameters bound, callable for every library number type.
class ShaderInstance {
 public:
  virtual ~ShaderInstance() = default;
#define SHADEBAKE_SHADE_VIRTUAL(S) virtual Shaded<S> shade(const ShadingGlobals<S>& g) const = 0;
  SHADEBAKE_FOR_EACH_NUMBER_TYPE(SHADEBAKE_SHADE_VIRTUAL)
#undef SHADEBAKE_SHADE_VIRTUAL
};

struct ShaderInfo {
  std::string name;
  std::string summary;
  Inputs inputs = 0;
  Derivatives derivatives = Derivatives::Normal;
  std::vector<ParamInfo> params;
  // Builds an instance from a JSON object of parameter values (missing ones take defaults).
  // Throws std::invalid_argument with a one-line message for unknown names or bad values.
  std::function<std::shared_ptr<const ShaderInstance>(const nlohmann::json&)> make;
};

// A shader struct Sh provides:
//   static constexpr const char* kName, kSummary;  static constexpr Inputs kInputs;
//   static constexpr Derivatives kDerivatives;  // TexcoordsOnly, None, Position (dPdu, dPdv), Normal
//   SHADEBAKE_PARAMETERS(LIST): the parameters, each declared once (shader_macros.hpp), which
//     gives the members and template <class Self, class F> static void params(Self&, F&&);
//   std::string validate() const;     // empty when the values are usable
//   template <class S> Shaded<S> shade(const ShadingGlobals<S>&) const;
template <class Sh>
class ShaderInstanceOf final : public ShaderInstance {
 public:
  explicit ShaderInstanceOf(const Sh& sh) : sh_(sh) {}
#define SHADEBAKE_SHADE_OVERRIDE(S) \
  Shaded<S> shade(const ShadingGlobals<S>& g) const override { return sh_.template shade<S>(g); }
  SHADEBAKE_FOR_EACH_NUMBER_TYPE(SHADEBAKE_SHADE_OVERRIDE)
#undef SHADEBAKE_SHADE_OVERRIDE
  const Sh& shader() const { return sh_; }

 private:
  Sh sh_;
};

// Parameter binding shared by every shader (defined in params.cpp). set_* throw
// std::invalid_argument naming the shader and the parameter.
void set_param(const std::string& shader, const std::string& name, const nlohmann::json& value, double& out);
void set_param(const std::string& shader, const std::string& name, const nlohmann::json& value, Color<double>& out);
[[noreturn]] void unknown_param(const std::string& shader, const std::string& name,
                                const std::vector<ParamInfo>& known);
void require_object(const std::string& shader, const nlohmann::json& params);
std::vector<std::string> json_keys(const nlohmann::json& params);
const nlohmann::json* json_find(const nlohmann::json& params, const std::string& key);

template <class Sh>
std::vector<ParamInfo> param_infos() {
  std::vector<ParamInfo> out;
  Sh defaults;
  Sh::params(defaults, [&](const char* name, auto& member) {
    using M = std::remove_cvref_t<decltype(member)>;
    if constexpr (std::is_same_v<M, double>)
      out.push_back({name, false, Color<double>(member)});
    else
      out.push_back({name, true, member});
  });
  return out;
}

// Builds the ShaderInfo of Sh (use in the shader's .cpp file, which thereby instantiates it).
template <class Sh>
ShaderInfo make_shader_info() {
  ShaderInfo info;
  info.name = Sh::kName;
  info.summary = Sh::kSummary;
  info.inputs = Sh::kInputs;
  info.derivatives = Sh::kDerivatives;
  info.params = param_infos<Sh>();
  info.make = [params = info.params](const nlohmann::json& values) {
    const std::string shader = Sh::kName;
    require_object(shader, values);
    for (const auto& key : json_keys(values)) {
      bool known = false;
      for (const auto& p : params) known = known || p.name == key;
      if (!known) unknown_param(shader, key, params);
    }
    Sh sh;
    Sh::params(sh, [&](const char* name, auto& member) {
      if (const nlohmann::json* v = json_find(values, name)) set_param(shader, name, *v, member);
    });
    std::string problem = sh.validate();
    if (!problem.empty()) throw std::invalid_argument("shader '" + shader + "': " + problem);
    return std::shared_ptr<const ShaderInstance>(std::make_shared<ShaderInstanceOf<Sh>>(sh));
  };
  return info;
}

// Helpers every shader uses.
template <class S>
Vec3<S> front_normal(const ShadingGlobals<S>& g) {  // Nf = faceforward(normalize(N), I)
  return shading::faceforward(shading::normalize(g.Nv()), g.I, g.Ng);
}
template <class S>
Vec3<S> view_vector(const ShadingGlobals<S>& g) {  // V = -normalize(I)
  return -shading::normalize(g.I);
}
inline std::string check_roughness(double r) {
  return r > 0.0 ? std::string() : "roughness must be > 0 (got " + std::to_string(r) + ")";
}

}  // namespace shaders
