// Descriptor and pipeline layouts, the mesh pipelines that display modes are made of, and the
// output (composite) pass. Internal to render/.
#pragma once

#include "render/descriptor_writer.hpp"
#include "render/mesh_push.hpp"
#include "render/vulkan_context.hpp"

#include "glsl/shared_constants.hpp"

#include <vulkan/vulkan_raii.hpp>

#include <glm/glm.hpp>

#include <string_view>

namespace render {

// The stages every mesh pipeline's push constants (MeshPush) are visible to.
inline constexpr vk::ShaderStageFlags kMeshPushStages =
    vk::ShaderStageFlagBits::eVertex | vk::ShaderStageFlagBits::eFragment;

// Mirrors the push constants of glsl/composite.frag.
struct CompositePush {
  glm::uvec4 target;  // x: width, y: slots per pixel, z: unused, w: output flags (renderer_impl.hpp)
};

// Translucent fragments kept per pixel at most (RendererOptions::oit_layers); defined once, in
// glsl/CMakeLists.txt.
inline constexpr int kMaxOitLayers = glsl::kMaxOitLayers;

// The descriptor sets of the mesh and composite pipelines, binding 0 first (descriptor_writer.hpp).
namespace set_bindings {
inline constexpr vk::ShaderStageFlags kFragment = vk::ShaderStageFlagBits::eFragment;
inline constexpr DescriptorBinding kStorage{vk::DescriptorType::eStorageBuffer, kFragment};
inline constexpr DescriptorBinding kSampled{vk::DescriptorType::eCombinedImageSampler, kFragment};
// Mesh set 0: the k-buffer's fragment counts, fragments and overflow count, the opaque depth.
inline constexpr DescriptorBinding kFrame[] = {kStorage, kStorage, kStorage, kSampled};
// Mesh set 1: a mode's two images (colour and error map, or a light field's values and table).
inline constexpr DescriptorBinding kMaterial[] = {kSampled, kSampled};
// Composite set 0: the opaque image, the k-buffer's counts and fragments.
inline constexpr DescriptorBinding kComposite[] = {kSampled, kStorage, kStorage};
}  // namespace set_bindings

// Descriptor and pipeline layouts, and the colour format of the frame's opaque image, which every
// mesh pipeline renders to: 8-bit sRGB (premultiplied; the output is 8-bit sRGB anyway), so that
// a frame without translucent fragments can be copied out as it is (renderer README, A frame).
struct PipelineLayouts {
  vk::raii::DescriptorSetLayout frame{nullptr};     // mesh set 0: k-buffer buffers, opaque depth
  vk::raii::DescriptorSetLayout material{nullptr};  // mesh set 1: two combined image samplers
  vk::raii::PipelineLayout mesh{nullptr};
  vk::raii::DescriptorSetLayout composite_set{nullptr};  // opaque image + k-buffer
  vk::raii::PipelineLayout composite{nullptr};
  vk::Format scene_color_format = vk::Format::eR8G8B8A8Srgb;
};

PipelineLayouts create_pipeline_layouts(const VulkanContext& ctx, vk::Format scene_color_format);

// A mesh pipeline layout: set 0 the frame's (layouts.frame), set 1 `material`, push constants
// MeshPush. Modes with a set 1 of their own use it, so that the frame's set 0 stays bound.
vk::raii::PipelineLayout create_mesh_layout(const VulkanContext& ctx, const PipelineLayouts& layouts,
                                            vk::DescriptorSetLayout material);

struct MeshPipelineDesc {
  std::string_view vertex = "mesh.vert";
  std::string_view fragment_opaque;       // e.g. "texture_opaque.frag"
  std::string_view fragment_translucent;  // e.g. "texture_translucent.frag"; empty: no translucent pipeline
  vk::Format depth_format;
  vk::SampleCountFlagBits samples;
  // A mode with descriptors of its own passes its layout (set 0 must be layouts.frame and the push
  // constants MeshPush, so that the frame's set 0 stays bound); null: layouts.mesh.
  vk::PipelineLayout layout = nullptr;
  bool normals = false;  // also feed the vertex normal, at location 2
};

// The two pipelines of a display mode: the opaque pass (multisampled colour + depth, depth write)
// and the translucent pass (single-sampled, no attachments: the shader tests the resolved opaque
// depth and appends to the k-buffer; absent when the description names no shader for it). Cull
// mode is dynamic (per material).
struct MeshPipelines {
  vk::raii::Pipeline opaque{nullptr};
  vk::raii::Pipeline translucent{nullptr};
};

MeshPipelines create_mesh_pipelines(const VulkanContext& ctx, const PipelineLayouts& layouts,
                                    const MeshPipelineDesc& desc);

// The output pass: a classic render pass (Dear ImGui 1.86's Vulkan backend needs one) with one
// colour attachment in `format`, left in `final_layout` (TRANSFER_SRC for offscreen images,
// PRESENT_SRC for swapchain images). `keep_contents`: the attachment already holds the frame
// (copied in, COLOR_ATTACHMENT_OPTIMAL) and the pass only draws the UI over it; the two kinds are
// compatible, so pipelines and framebuffers made for one serve the other.
vk::raii::RenderPass create_output_render_pass(const VulkanContext& ctx, vk::Format format,
                                               vk::ImageLayout final_layout, bool keep_contents = false);

// The composite pass in two variants: without translucent fragments, and with the k-buffer
// blended over the opaque image.
struct CompositePipelines {
  vk::raii::Pipeline opaque{nullptr};
  vk::raii::Pipeline translucent{nullptr};
  vk::Pipeline get(bool with_translucent) const { return with_translucent ? *translucent : *opaque; }
};

CompositePipelines create_composite_pipelines(const VulkanContext& ctx, const PipelineLayouts& layouts,
                                              const vk::raii::RenderPass& render_pass);

}  // namespace render
