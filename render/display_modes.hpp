// Display modes: how an object's surface colour is computed. Each mode owns its pipelines (opaque
// and translucent pass) and prepares per-object GPU state (textures, descriptor sets) at load
// time. "texture" and "gltf" live in display_modes.cpp, "lightfield" and "svbrdf" in a file each;
// a new mode is a class and one line in create_display_modes(). Internal to render/.
#pragma once

#include "render/gpu_resources.hpp"
#include "render/pipelines.hpp"
#include "render/view_scene.hpp"

#include <vulkan/vulkan_raii.hpp>

#include <functional>
#include <memory>
#include <string>

namespace render {

enum class Pass { Opaque, Translucent };

struct GpuPrimitive {
  Buffer vertices;
  Buffer indices;  // empty for non-indexed draws
  vk::IndexType index_type = vk::IndexType::eUint32;
  std::uint32_t count = 0;  // indices, or vertices when not indexed
  bool indexed = false;
  int material = -1;
};

// An object's geometry on the GPU, shared by all of its display modes.
struct GpuModel {
  std::vector<std::vector<GpuPrimitive>> meshes;  // [mesh][primitive]
  std::vector<MeshInstance> instances;
  std::vector<GltfMaterial> materials;
  const GltfMaterial& material(int index) const;
};

GpuModel upload_model(const VulkanContext& ctx, const Model& model);

// Per-object state of one display mode (textures, descriptor sets).
class ModeBinding {
 public:
  virtual ~ModeBinding() = default;
};

// What a frame tells every mode.
struct DrawContext {
  glm::dmat4 clip_from_world{1.0};
  std::uint32_t width = 0;       // framebuffer width (k-buffer addressing)
  std::uint32_t oit_layers = 0;  // fragment slots per pixel
  bool error_overlay = false;
  glm::vec2 error_range_log2{-12.0f, 0.0f};  // heat map scale (log2 of the bound width)
  vk::DescriptorSet frame_set;               // set 0
  vk::PipelineLayout layout;
  glm::dvec3 eye{0.0};                              // camera position, world space
  const std::vector<SceneLight>* lights = nullptr;  // FrameView::lights
};

// One object as a mode draws it.
struct ObjectDraw {
  const GpuModel& model;
  const ModeBinding& binding;
  bool translucent;  // its fragments can be partly transparent in this mode
  float max_error;   // largest baked error (texture mode)
};

// Shared resources a mode may use.
struct ModeResources {
  const VulkanContext& ctx;
  const PipelineLayouts& layouts;
  vk::Format depth_format;
  vk::SampleCountFlagBits samples;
  const GpuImage& white;  // 1x1 RGBA8 sRGB (1, 1, 1, 1): no base colour texture
  const GpuImage& zero;   // 1x1 R32 float 0: no error map
  vk::Sampler default_sampler;
  // Reports a problem that does not stop the frame (Renderer::warnings(); printed once).
  std::function<void(const std::string&)> warn;
};

class DisplayModeRenderer {
 public:
  virtual ~DisplayModeRenderer() = default;
  virtual DisplayMode mode() const = 0;
  // Uploads what this mode needs for one object; nullptr when the object has no data for it.
  virtual std::unique_ptr<ModeBinding> prepare(const SceneObject& object) = 0;
  // Records the object's draws for one pass (pipeline, descriptor sets, push constants).
  virtual void draw(const vk::raii::CommandBuffer& cmd, Pass pass, const ObjectDraw& object,
                    const DrawContext& frame) const = 0;
  // Records what the mode needs once per frame before the passes, outside any rendering (e.g. the
  // frame's lights into a uniform buffer with vkCmdUpdateBuffer, ordered in the queue against the
  // frames still in flight).
  virtual void record_frame_setup(const vk::raii::CommandBuffer& cmd, const DrawContext& frame) const {
    (void)cmd, (void)frame;
  }
};

std::vector<std::unique_ptr<DisplayModeRenderer>> create_display_modes(const ModeResources& resources);

}  // namespace render
