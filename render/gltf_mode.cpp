// Display mode "gltf": any glTF file in its own materials, unlit: baseColorFactor times the
// baseColorTexture (sRGB, straight alpha), with alphaMode OPAQUE, MASK and BLEND.
#include "render/mode_common.hpp"

#include <map>

namespace render {
namespace {

class GltfBinding : public ModeBinding {
 public:
  std::map<int, GpuImage> images;           // by glTF image index
  std::vector<vk::raii::Sampler> samplers;  // by glTF texture index
  vk::raii::Sampler error_sampler{nullptr};
  vk::raii::DescriptorPool pool{nullptr};
  std::vector<vk::raii::DescriptorSet> sets;  // by material index; the last is the default material
};

class GltfMode : public DisplayModeRenderer {
 public:
  explicit GltfMode(const ModeResources& r)
      : r_(r),
        pipelines_(create_mesh_pipelines(
            r.ctx, r.layouts, {"mesh.vert", "gltf_opaque.frag", "gltf_translucent.frag", r.depth_format, r.samples})) {}

  DisplayMode mode() const override { return DisplayMode::Gltf; }

  std::unique_ptr<ModeBinding> prepare(const SceneObject& object) override {
    const Model& m = object.model;
    auto b = std::make_unique<GltfBinding>();
    for (const Texture& t : m.textures) b->samplers.push_back(create_sampler(r_.ctx, t.sampler));
    b->error_sampler = create_sampler(
        r_.ctx, Sampler{Filter::Nearest, Filter::Nearest, MipFilter::None, Wrap::ClampToEdge, Wrap::ClampToEdge});
    b->pool = create_set_pool(r_.ctx, std::uint32_t(m.materials.size() + 1));
    auto set_for = [&](const GltfMaterial& mat) {
      vk::ImageView view = *r_.white.view;
      vk::Sampler sampler = r_.default_sampler;
      if (mat.base_color_texture >= 0) {
        const int image = m.textures[std::size_t(mat.base_color_texture)].image;
        auto it = b->images.find(image);
        if (it == b->images.end())
          it = b->images
                   .emplace(image,
                            upload_texture(r_.ctx, build_mip_chain(m.images[std::size_t(image)], ColorEncoding::Srgb),
                                           vk::Format::eR8G8B8A8Srgb))
                   .first;
        view = *it->second.view;
        sampler = *b->samplers[std::size_t(mat.base_color_texture)];
      }
      b->sets.push_back(
          create_material_set(r_.ctx, r_.layouts, b->pool, view, sampler, *r_.zero.view, *b->error_sampler));
    };
    for (const GltfMaterial& mat : m.materials) set_for(mat);
    set_for(GltfMaterial{});
    return b;
  }

  void draw(const vk::raii::CommandBuffer& cmd, Pass pass, const ObjectDraw& object,
            const DrawContext& frame) const override {
    if (pass == Pass::Translucent && !object.translucent) return;
    const auto& b = static_cast<const GltfBinding&>(object.binding);
    cmd.bindPipeline(vk::PipelineBindPoint::eGraphics,
                     pass == Pass::Opaque ? *pipelines_.opaque : *pipelines_.translucent);
    for (const MeshInstance& inst : object.model.instances) {
      for (const GpuPrimitive& p : object.model.meshes[std::size_t(inst.mesh)]) {
        const GltfMaterial& mat = object.model.material(p.material);
        if (pass == Pass::Translucent && mat.alpha_mode != AlphaMode::Blend) continue;
        MeshPush push = base_push(frame, inst);
        push.base_color = mat.base_color_factor;
        switch (mat.alpha_mode) {
          case AlphaMode::Opaque:
            push.alpha = glm::vec4(0.0f, 0.0f, 0.0f, 0.0f);
            break;
          case AlphaMode::Mask:
            push.alpha = glm::vec4(mat.alpha_cutoff, mat.alpha_cutoff, 1.0f, 0.0f);
            break;
          case AlphaMode::Blend:
            push.alpha = glm::vec4(1.0f - kAlphaEpsilon, kAlphaEpsilon, 1.0f, 0.0f);
            break;
        }
        const std::size_t set = p.material >= 0 ? std::size_t(p.material) : b.sets.size() - 1;
        cmd.bindDescriptorSets(vk::PipelineBindPoint::eGraphics, frame.layout, 1, *b.sets[set], {});
        cmd.pushConstants<MeshPush>(frame.layout, vk::ShaderStageFlagBits::eVertex | vk::ShaderStageFlagBits::eFragment,
                                    0, push);
        draw_primitive(cmd, p, mat.double_sided);
      }
    }
  }

 private:
  const ModeResources& r_;
  MeshPipelines pipelines_;
};

}  // namespace

std::unique_ptr<DisplayModeRenderer> create_gltf_mode(const ModeResources& resources) {
  return std::make_unique<GltfMode>(resources);
}

}  // namespace render
