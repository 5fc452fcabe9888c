// Display mode "texture": the baked value texture (value.exr: linear, premultiplied RGBA), unlit,
// with trilinear mipmapping; the error map (error.exr) as an optional heat-map overlay. Shader
// variants rather than uniform branches (llvmpipe runs both sides of a branch): with or without
// the overlay, and a discard-free opaque variant for fully opaque textures.
#include "render/mode_common.hpp"

namespace render {
namespace {

class TextureBinding : public ModeBinding {
 public:
  GpuImage value;
  GpuImage error;  // empty: the shared zero image is bound instead
  vk::raii::Sampler value_sampler{nullptr};
  vk::raii::Sampler error_sampler{nullptr};
  vk::raii::DescriptorPool pool{nullptr};
  vk::raii::DescriptorSet set{nullptr};
  // Back faces are culled only when nothing can be seen through the surface: holes and
  // translucency show the far side of the model, whose inside faces away from the camera.
  bool see_through = false;
  // Every texel is opaque (so is every filtered value): the opaque pass needs no discard.
  bool solid = false;
};

// The pipelines of one overlay setting.
struct TexturePipelines {
  MeshPipelines cutout;  // opaque pass with discard (holes, translucent parts) + translucent pass
  MeshPipelines solid;   // opaque pass only, no discard
};

TexturePipelines create_texture_pipelines(const ModeResources& r, bool overlay) {
  const std::string_view vert = "mesh.vert";
  return {create_mesh_pipelines(
              r.ctx, r.layouts,
              {vert, overlay ? "texture_overlay_opaque.frag" : "texture_opaque.frag",
               overlay ? "texture_overlay_translucent.frag" : "texture_translucent.frag", r.depth_format, r.samples}),
          create_mesh_pipelines(
              r.ctx, r.layouts,
              {vert, overlay ? "texture_overlay_solid.frag" : "texture_solid.frag", {}, r.depth_format, r.samples})};
}

class TextureMode : public DisplayModeRenderer {
 public:
  explicit TextureMode(const ModeResources& r)
      : r_(r), plain_(create_texture_pipelines(r, false)), overlay_(create_texture_pipelines(r, true)) {}

  DisplayMode mode() const override { return DisplayMode::Texture; }

  std::unique_ptr<ModeBinding> prepare(const SceneObject& object) override {
    if (!object.texture) return nullptr;
    auto b = std::make_unique<TextureBinding>();
    const BakedTexture& t = *object.texture;
    b->see_through = !t.fully_opaque || object.translucent(DisplayMode::Texture);
    b->solid = !b->see_through;
    b->value = upload_texture(r_.ctx, build_mip_chain(t.value, ColorEncoding::Linear), vk::Format::eR16G16B16A16Sfloat);
    // The baked texture replaces the model's base colour texture: sample it the same way.
    Sampler sampler;
    for (const GltfMaterial& m : object.model.materials)
      if (m.base_color_texture >= 0) {
        sampler = object.model.textures[std::size_t(m.base_color_texture)].sampler;
        sampler.mip = MipFilter::Linear;  // the bake's mip chain is always used
        sampler.min = sampler.mag = Filter::Linear;
        break;
      }
    b->value_sampler = create_sampler(r_.ctx, sampler);
    // Error values are shown per texel, unfiltered (R32 float need not be filterable).
    b->error_sampler = create_sampler(
        r_.ctx, Sampler{Filter::Nearest, Filter::Nearest, MipFilter::None, Wrap::ClampToEdge, Wrap::ClampToEdge});
    vk::ImageView error_view = *r_.zero.view;
    if (!t.error.empty()) {
      b->error = upload_texture(r_.ctx, {t.error}, vk::Format::eR32Sfloat);
      error_view = *b->error.view;
    }
    b->pool = create_set_pool(r_.ctx, 1);
    b->set = create_material_set(r_.ctx, r_.layouts, b->pool, *b->value.view, *b->value_sampler, error_view,
                                 *b->error_sampler);
    return b;
  }

  void draw(const vk::raii::CommandBuffer& cmd, Pass pass, const ObjectDraw& object,
            const DrawContext& frame) const override {
    if (pass == Pass::Translucent && !object.translucent) return;
    const auto& b = static_cast<const TextureBinding&>(object.binding);
    const TexturePipelines& p = frame.error_overlay ? overlay_ : plain_;
    cmd.bindPipeline(vk::PipelineBindPoint::eGraphics, pass == Pass::Translucent ? *p.cutout.translucent
                                                       : b.solid                 ? *p.solid.opaque
                                                                                 : *p.cutout.opaque);
    cmd.bindDescriptorSets(vk::PipelineBindPoint::eGraphics, frame.layout, 1, *b.set, {});
    for (const MeshInstance& inst : object.model.instances) {
      MeshPush push = base_push(frame, inst);
      // Translucent objects split fragments at (almost) 0 and 1; opaque ones are cut out at 0.5
      // so that a stray partial alpha (filtering at a chart border) never leaves a hole.
      push.alpha = object.translucent ? glm::vec4(1.0f - kAlphaEpsilon, kAlphaEpsilon, 1.0f, 0.0f)
                                      : glm::vec4(0.5f, 0.5f, 1.0f, 0.0f);
      push.overlay =
          glm::vec4(frame.error_overlay ? 1.0f : 0.0f, frame.error_range_log2.x, frame.error_range_log2.y, 0.0f);
      cmd.pushConstants<MeshPush>(frame.layout, vk::ShaderStageFlagBits::eVertex | vk::ShaderStageFlagBits::eFragment,
                                  0, push);
      for (const GpuPrimitive& p : object.model.meshes[std::size_t(inst.mesh)])
        draw_primitive(cmd, p, b.see_through || object.model.material(p.material).double_sided);
    }
  }

 private:
  const ModeResources& r_;
  TexturePipelines plain_, overlay_;
};

}  // namespace

std::unique_ptr<DisplayModeRenderer> create_texture_mode(const ModeResources& resources) {
  return std::make_unique<TextureMode>(resources);
}

}  // namespace render
