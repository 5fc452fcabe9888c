// Helpers shared by the display modes' implementations. Internal to render/.
#pragma once

#include "render/display_modes.hpp"

namespace render {

// Push constants with the transform and k-buffer addressing filled in.
MeshPush base_push(const DrawContext& frame, const MeshInstance& instance);

// Binds one primitive's buffers and draws it, culling back faces unless the material is
// double-sided.
void draw_primitive(const vk::raii::CommandBuffer& cmd, const GpuPrimitive& primitive, bool double_sided);

// A pool for `sets` material descriptor sets (two combined image samplers each).
vk::raii::DescriptorPool create_set_pool(const VulkanContext& ctx, std::uint32_t sets);

vk::raii::DescriptorSet create_material_set(const VulkanContext& ctx, const PipelineLayouts& layouts,
                                            const vk::raii::DescriptorPool& pool, vk::ImageView colour,
                                            vk::Sampler colour_sampler, vk::ImageView error, vk::Sampler error_sampler);

std::unique_ptr<DisplayModeRenderer> create_texture_mode(const ModeResources& resources);
std::unique_ptr<DisplayModeRenderer> create_gltf_mode(const ModeResources& resources);
std::unique_ptr<DisplayModeRenderer> create_lightfield_mode(const ModeResources& resources);
std::unique_ptr<DisplayModeRenderer> create_svbrdf_mode(const ModeResources& resources);

}  // namespace render
