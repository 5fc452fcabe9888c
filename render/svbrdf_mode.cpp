// Display mode "svbrdf": the BRDF maps of a bake (bake/svbrdf/maps.hpp) evaluated per pixel with
// each texel's lobe model (glsl/include/renderman_lobe.glsl or ward.glsl) under the frame's lights
// (FrameView::lights: ambient, distant and point lights, at most kMaxLights of the latter), which
// the viewer moves.
//
// Set 1 (glsl/include/svbrdf_bindings.glsl): the five parameter maps (RGBA16F, trilinear mips built
// on the CPU like the texture mode's; parameters are filtered as numbers, the shader renormalises
// the normal and clamps the roughness), the fit-error map (R32F, nearest) for the overlay, the
// frame's lights (one uniform buffer for the mode, written by vkCmdUpdateBuffer before each
// frame's passes) and the object's instance transforms (a uniform buffer per object, written once;
// the instance index travels in MeshPush::target.z). Set 0 and the push constants are the mesh
// layout's, so the frame's set 0 stays bound across modes.
#include "render/mode_common.hpp"
#include "render/svbrdf_uniforms.hpp"

#include <stdexcept>

namespace render {
namespace {

constexpr int kMaxLights = glsl::kSvbrdfMaxLights;  // the size svbrdf_bindings.glsl is compiled with
constexpr int kMaxInstances = glsl::kSvbrdfMaxInstances;
using FrameUniforms = SvbrdfFrameUniforms;
using InstanceUniforms = SvbrdfInstanceUniforms;

constexpr int kMaps = 5;  // diffuse, specular, lobe, normal, ambient

class SvbrdfBinding : public ModeBinding {
 public:
  GpuImage maps[kMaps];
  GpuImage error;
  Buffer instances;
  vk::raii::Sampler map_sampler{nullptr};
  vk::raii::Sampler error_sampler{nullptr};
  vk::raii::DescriptorPool pool{nullptr};
  vk::raii::DescriptorSet set{nullptr};
  bool see_through = false;
};

// Set 1, binding 0 first: the maps, the error map, the frame's lights, the instance transforms.
constexpr DescriptorBinding kMap{vk::DescriptorType::eCombinedImageSampler, vk::ShaderStageFlagBits::eFragment};
constexpr DescriptorBinding kSetBindings[] = {kMap,
                                              kMap,
                                              kMap,
                                              kMap,
                                              kMap,
                                              kMap,
                                              {vk::DescriptorType::eUniformBuffer, vk::ShaderStageFlagBits::eFragment},
                                              {vk::DescriptorType::eUniformBuffer, vk::ShaderStageFlagBits::eVertex}};
static_assert(std::size(kSetBindings) == kMaps + 3);

// The frame's lights as the shader takes them; `dropped`: the distant and point lights beyond
// the shader's kMaxLights, which it cannot show.
FrameUniforms frame_uniforms(const DrawContext& frame, std::size_t& dropped) {
  FrameUniforms u;
  dropped = 0;
  u.eye = glm::vec4(glm::vec3(frame.eye), 1.0f);
  std::uint32_t n = 0;
  if (frame.lights)
    for (const SceneLight& l : *frame.lights) {
      const glm::vec3 c = l.color * l.intensity;
      if (l.type == SceneLight::Type::Ambient) {
        u.ambient += glm::vec4(c, 0.0f);
        continue;
      }
      if (n >= std::uint32_t(kMaxLights)) {
        ++dropped;
        continue;
      }
      if (l.type == SceneLight::Type::Distant) {
        const glm::dvec3 d = glm::length(l.direction) > 0.0 ? glm::normalize(-l.direction) : glm::dvec3(0, 0, 1);
        u.light_vector[n] = glm::vec4(glm::vec3(d), 0.0f);
      } else {
        u.light_vector[n] = glm::vec4(glm::vec3(l.position), 1.0f);
      }
      u.light_color[n] = glm::vec4(c, 0.0f);
      ++n;
    }
  u.count.x = n;
  return u;
}

class SvbrdfMode : public DisplayModeRenderer {
 public:
  explicit SvbrdfMode(const ModeResources& r)
      : r_(r),
        set_layout_(create_set_layout(r.ctx, kSetBindings)),
        layout_(create_mesh_layout(r.ctx, r.layouts, *set_layout_)) {
    MeshPipelineDesc d{"svbrdf.vert", "svbrdf_opaque.frag", "svbrdf_translucent.frag", r.depth_format, r.samples};
    d.layout = *layout_;
    d.normals = true;
    pipelines_ = create_mesh_pipelines(r.ctx, r.layouts, d);
    frame_ = create_buffer(r.ctx, sizeof(FrameUniforms),
                           vk::BufferUsageFlagBits::eUniformBuffer | vk::BufferUsageFlagBits::eTransferDst, false);
  }

  DisplayMode mode() const override { return DisplayMode::Svbrdf; }

  std::unique_ptr<ModeBinding> prepare(const SceneObject& object) override {
    if (!object.svbrdf) return nullptr;
    const BakedSvbrdf& s = *object.svbrdf;
    if (object.model.instances.size() > std::size_t(kMaxInstances))
      throw std::runtime_error(object.name + ": the svbrdf mode draws at most " + std::to_string(kMaxInstances) +
                               " instances of a model");
    auto b = std::make_unique<SvbrdfBinding>();
    b->see_through = !s.fully_opaque || object.translucent(DisplayMode::Svbrdf);
    const Image* images[kMaps] = {&s.diffuse, &s.specular, &s.lobe, &s.normal, &s.ambient};
    for (int k = 0; k < kMaps; ++k)
      b->maps[k] =
          upload_texture(r_.ctx, build_mip_chain(*images[k], ColorEncoding::Linear), vk::Format::eR16G16B16A16Sfloat);
    b->error = upload_texture(r_.ctx, {s.error}, vk::Format::eR32Sfloat);
    // The maps hold a chart layout: clamp, trilinear (like the glTF copy's sampler).
    b->map_sampler = create_sampler(
        r_.ctx, Sampler{Filter::Linear, Filter::Linear, MipFilter::Linear, Wrap::ClampToEdge, Wrap::ClampToEdge});
    b->error_sampler = create_sampler(
        r_.ctx, Sampler{Filter::Nearest, Filter::Nearest, MipFilter::None, Wrap::ClampToEdge, Wrap::ClampToEdge});
    InstanceUniforms inst{};
    for (std::size_t i = 0; i < object.model.instances.size(); ++i) {
      const glm::dmat4& w = object.model.instances[i].world;
      inst.world[i] = glm::mat4(w);
      inst.normal[i] = glm::mat4(glm::transpose(glm::inverse(glm::dmat3(w))));
    }
    b->instances = upload_buffer(r_.ctx, &inst, sizeof inst, vk::BufferUsageFlagBits::eUniformBuffer);

    b->pool = create_descriptor_pool(r_.ctx, {kSetBindings});
    b->set = allocate_set(r_.ctx, b->pool, set_layout_);
    DescriptorWriter writer(kSetBindings, *b->set);
    for (const GpuImage& map : b->maps) writer.image(*b->map_sampler, *map.view);
    writer.image(*b->error_sampler, *b->error.view)
        .buffer(*frame_.buffer, sizeof(FrameUniforms))
        .buffer(*b->instances.buffer, sizeof(InstanceUniforms))
        .update(r_.ctx);
    return b;
  }

  void record_frame_setup(const vk::raii::CommandBuffer& cmd, const DrawContext& frame) const override {
    using S = vk::PipelineStageFlagBits2;
    using A = vk::AccessFlagBits2;
    std::size_t dropped = 0;
    const FrameUniforms u = frame_uniforms(frame, dropped);
    if (dropped > 0 && !warned_dropped_lights_) {
      warned_dropped_lights_ = true;  // once: the viewer's lights change every frame
      r_.warn("the svbrdf mode shows at most " + std::to_string(kMaxLights) + " distant and point lights; " +
              std::to_string(dropped) + " of the frame's " + std::to_string(dropped + kMaxLights) + " are not shown");
    }
    // The frames still in flight read the buffer before this update overwrites it (same queue).
    memory_barrier(cmd, S::eFragmentShader, A::eUniformRead, S::eCopy, A::eTransferWrite);
    cmd.updateBuffer<FrameUniforms>(*frame_.buffer, 0, u);
    memory_barrier(cmd, S::eCopy, A::eTransferWrite, S::eFragmentShader, A::eUniformRead);
  }

  void draw(const vk::raii::CommandBuffer& cmd, Pass pass, const ObjectDraw& object,
            const DrawContext& frame) const override {
    if (pass == Pass::Translucent && !object.translucent) return;
    const auto& b = static_cast<const SvbrdfBinding&>(object.binding);
    cmd.bindPipeline(vk::PipelineBindPoint::eGraphics,
                     pass == Pass::Opaque ? *pipelines_.opaque : *pipelines_.translucent);
    cmd.bindDescriptorSets(vk::PipelineBindPoint::eGraphics, *layout_, 1, *b.set, {});
    for (std::size_t i = 0; i < object.model.instances.size(); ++i) {
      const MeshInstance& inst = object.model.instances[i];
      MeshPush push = base_push(frame, inst);
      push.alpha = object.translucent ? glm::vec4(1.0f - kAlphaEpsilon, kAlphaEpsilon, 1.0f, 0.0f)
                                      : glm::vec4(0.5f, 0.5f, 1.0f, 0.0f);
      push.overlay =
          glm::vec4(frame.error_overlay ? 1.0f : 0.0f, frame.error_range_log2.x, frame.error_range_log2.y, 0.0f);
      push.target.z = std::uint32_t(i);
      cmd.pushConstants<MeshPush>(*layout_, vk::ShaderStageFlagBits::eVertex | vk::ShaderStageFlagBits::eFragment, 0,
                                  push);
      for (const GpuPrimitive& p : object.model.meshes[std::size_t(inst.mesh)])
        draw_primitive(cmd, p, b.see_through || object.model.material(p.material).double_sided);
    }
  }

 private:
  const ModeResources& r_;
  vk::raii::DescriptorSetLayout set_layout_;
  vk::raii::PipelineLayout layout_;
  MeshPipelines pipelines_;
  Buffer frame_;
  mutable bool warned_dropped_lights_ = false;  // set while recording a frame (a const method)
};

}  // namespace

std::unique_ptr<DisplayModeRenderer> create_svbrdf_mode(const ModeResources& resources) {
  return std::make_unique<SvbrdfMode>(resources);
}

}  // namespace render
