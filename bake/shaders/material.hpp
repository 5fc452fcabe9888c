#pragma once
// A material: a shader with bound parameters, the surface colour and opacity (Cs, Os), and the
// per-material shader-space transform (shader_from_world, identity by default).
#include <memory>

#include "shaders/shader.hpp"

namespace shaders {

class Material {
 public:
  Material(const ShaderInfo& info, std::shared_ptr<const ShaderInstance> impl, Color<double> Cs, double Os,
           const shading::Transform& shader_from_world)
      : info_(&info), impl_(std::move(impl)), Cs_(Cs), Os_(Os), xf_(shader_from_world) {}

  const ShaderInfo& shader() const { return *info_; }
  const std::string& shader_name() const { return info_->name; }
  Inputs inputs() const { return info_->inputs; }
  Derivatives derivatives() const { return info_->derivatives; }
  const Color<double>& Cs() const { return Cs_; }
  double Os() const { return Os_; }
  const shading::Transform& shader_from_world() const { return xf_; }
  const ShaderInstance& instance() const { return *impl_; }

  // Fills the material's part of the globals (Cs, Os, shader space).
  template <class S>
  void apply(ShadingGlobals<S>& g) const {
    g.Cs = Cs_;
    g.Os = Os_;
    g.shader_from_world = xf_;
  }
  // Runs the shader on globals that apply() has completed.
  template <class S>
  Shaded<S> shade(const ShadingGlobals<S>& g) const {
    return impl_->shade(g);
  }

 private:
  const ShaderInfo* info_;
  std::shared_ptr<const ShaderInstance> impl_;
  Color<double> Cs_;
  double Os_;
  shading::Transform xf_;
};

}  // namespace shaders
