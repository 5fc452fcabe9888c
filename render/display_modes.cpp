#include "render/display_modes.hpp"

#include "render/mode_common.hpp"

namespace render {

const GltfMaterial& GpuModel::material(int index) const {
  static const GltfMaterial kDefault{};
  return index >= 0 && std::size_t(index) < materials.size() ? materials[std::size_t(index)] : kDefault;
}

GpuModel upload_model(const VulkanContext& ctx, const Model& model) {
  GpuModel out;
  out.instances = model.instances;
  out.materials = model.materials;
  for (const Mesh& mesh : model.meshes) {
    std::vector<GpuPrimitive> prims;
    for (const Primitive& p : mesh.primitives) {
      GpuPrimitive g;
      g.material = p.material;
      g.vertices = upload_buffer(ctx, p.vertices.data(), p.vertices.size() * sizeof(Vertex),
                                 vk::BufferUsageFlagBits::eVertexBuffer);
      if (p.index_width == IndexWidth::None) {
        g.count = std::uint32_t(p.vertices.size());
      } else {
        g.indexed = true;
        g.count = std::uint32_t(p.indices.size());
        if (p.index_width == IndexWidth::U16) {
          std::vector<std::uint16_t> narrow(p.indices.begin(), p.indices.end());
          g.index_type = vk::IndexType::eUint16;
          g.indices = upload_buffer(ctx, narrow.data(), narrow.size() * sizeof(std::uint16_t),
                                    vk::BufferUsageFlagBits::eIndexBuffer);
        } else {
          g.index_type = vk::IndexType::eUint32;
          g.indices = upload_buffer(ctx, p.indices.data(), p.indices.size() * sizeof(std::uint32_t),
                                    vk::BufferUsageFlagBits::eIndexBuffer);
        }
      }
      prims.push_back(std::move(g));
    }
    out.meshes.push_back(std::move(prims));
  }
  return out;
}

MeshPush base_push(const DrawContext& frame, const MeshInstance& instance) {
  MeshPush push{};
  push.clip_from_object = glm::mat4(frame.clip_from_world * instance.world);
  push.base_color = glm::vec4(1.0f);
  push.target = glm::uvec4(frame.width, frame.oit_layers, 0, 0);
  return push;
}

void draw_primitive(const vk::raii::CommandBuffer& cmd, const GpuPrimitive& p, bool double_sided) {
  cmd.setCullMode(double_sided ? vk::CullModeFlagBits::eNone : vk::CullModeFlagBits::eBack);
  cmd.bindVertexBuffers(0, *p.vertices.buffer, vk::DeviceSize{0});
  if (p.indexed) {
    cmd.bindIndexBuffer(*p.indices.buffer, 0, p.index_type);
    cmd.drawIndexed(p.count, 1, 0, 0, 0);
  } else {
    cmd.draw(p.count, 1, 0, 0);
  }
}

vk::raii::DescriptorPool create_set_pool(const VulkanContext& ctx, std::uint32_t sets) {
  return create_descriptor_pool(ctx, {set_bindings::kMaterial}, sets);
}

vk::raii::DescriptorSet create_material_set(const VulkanContext& ctx, const PipelineLayouts& layouts,
                                            const vk::raii::DescriptorPool& pool, vk::ImageView colour,
                                            vk::Sampler colour_sampler, vk::ImageView error,
                                            vk::Sampler error_sampler) {
  vk::raii::DescriptorSet set = allocate_set(ctx, pool, layouts.material);
  DescriptorWriter(set_bindings::kMaterial, *set).image(colour_sampler, colour).image(error_sampler, error).update(ctx);
  return set;
}

std::vector<std::unique_ptr<DisplayModeRenderer>> create_display_modes(const ModeResources& resources) {
  std::vector<std::unique_ptr<DisplayModeRenderer>> modes;
  modes.push_back(create_texture_mode(resources));
  modes.push_back(create_gltf_mode(resources));
  modes.push_back(create_lightfield_mode(resources));
  modes.push_back(create_svbrdf_mode(resources));
  return modes;
}

}  // namespace render
