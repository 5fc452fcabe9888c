// Display mode "lightfield": the proxy mesh (the model the slabs were cast against) shaded per
// fragment by the depth-corrected light-field lookup of the fragment's point seen from the eye
// (glsl/lightfield.frag, the lookup in glsl/include/lightfield_lookup.glsl), and the upload of a
// container as 2-D array textures.
#include "render/lightfield_gpu.hpp"
#include "render/mode_common.hpp"

#include "render/baked_lightfield.hpp"

#include "lightfield/quadrilinear.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace render {

namespace {

vk::raii::Sampler make_sampler(const VulkanContext& ctx, vk::Filter filter) {
  const auto clamp = vk::SamplerAddressMode::eClampToEdge;
  return vk::raii::Sampler(ctx.device, vk::SamplerCreateInfo{.magFilter = filter,
                                                             .minFilter = filter,
                                                             .mipmapMode = vk::SamplerMipmapMode::eNearest,
                                                             .addressModeU = clamp,
                                                             .addressModeV = clamp,
                                                             .addressModeW = clamp,
                                                             .maxLod = 0.25f});
}

// The texture format of a container's values (BC layers upload as stored: tiles stay on block
// boundaries because the image resolutions of a block-compressed container are multiples of 4).
vk::Format value_format(lightfield::ValueFormat f) {
  switch (f) {
    case lightfield::ValueFormat::Rgba16f:
      return vk::Format::eR16G16B16A16Sfloat;
    case lightfield::ValueFormat::Rgba32f:
      return vk::Format::eR32G32B32A32Sfloat;
    case lightfield::ValueFormat::Bc1Srgb:
      return vk::Format::eBc1RgbaSrgbBlock;
    case lightfield::ValueFormat::Bc3Srgb:
      return vk::Format::eBc3SrgbBlock;
  }
  throw std::runtime_error("light field: unknown value format");
}

// The slab table of lightfield_lookup.glsl.
std::vector<float> slab_table(const lightfield::LightFieldHeader& h, const LightFieldGpu& gpu) {
  std::vector<float> t(4 * (2 + 7 * 6), 0.0f);
  const lightfield::SlabGrid& g = h.grid;
  auto put = [&](int texel, float x, float y, float z, float w) {
    t[4 * std::size_t(texel)] = x;
    t[4 * std::size_t(texel) + 1] = y;
    t[4 * std::size_t(texel) + 2] = z;
    t[4 * std::size_t(texel) + 3] = w;
  };
  auto put_vec = [&](int texel, const glm::dvec3& v, double w) {
    put(texel, float(v.x), float(v.y), float(v.z), float(w));
  };
  put(0, float(g.ns), float(g.nt), float(g.nu), float(g.nv));
  // w: 1 where the depths are BC4 codes (lf_decode_depth), 0 where they are stored as they are.
  put(1, float(gpu.tiles_x), float(gpu.tiles_y), float(gpu.tiles_x * gpu.tiles_y),
      lightfield::is_block_compressed(h.value_format) ? 1.0f : 0.0f);
  for (std::size_t k = 0; k < h.slabs.size(); ++k) {
    const lightfield::Slab& s = h.slabs[k].geometry;
    const int base = 2 + 7 * lightfield::default_slab_index(s.id);
    const int axis = s.id.axis;
    put(base, 1.0f, float(k * g.layers()), lightfield::depth_tolerance(s, g, h.bounds), 0.0f);
    auto inv2 = [](const glm::dvec3& e) { return 1.0 / (e.x * e.x + e.y * e.y + e.z * e.z); };
    put_vec(base + 1, s.camera.origin, h.bounds.min[axis]);
    put_vec(base + 2, s.camera.edge_a, inv2(s.camera.edge_a));
    put_vec(base + 3, s.camera.edge_b, inv2(s.camera.edge_b));
    put_vec(base + 4, s.image.origin, 1.0 / (h.bounds.max[axis] - h.bounds.min[axis]));
    put_vec(base + 5, s.image.edge_a, inv2(s.image.edge_a));
    put_vec(base + 6, s.image.edge_b, inv2(s.image.edge_b));
  }
  return t;
}

}  // namespace

namespace {

// The regions `region_of(slab)` of every slab as one array texture of `gpu`'s tiling, uploaded from
// the blob as stored.
template <class RegionOf>
LayeredImage upload_layers(const VulkanContext& ctx, const lightfield::LightFieldFile& file, const LightFieldGpu& gpu,
                           vk::Format format, std::uint64_t layer_bytes, RegionOf region_of) {
  const lightfield::LightFieldHeader& h = file.header;
  const lightfield::SlabGrid& g = h.grid;
  const std::uint32_t tiles = gpu.tiles_x * gpu.tiles_y;
  LayeredImage out;
  out.image = vk::raii::Image(
      ctx.device,
      vk::ImageCreateInfo{.imageType = vk::ImageType::e2D,
                          .format = format,
                          .extent = {std::uint32_t(g.nu) * gpu.tiles_x, std::uint32_t(g.nv) * gpu.tiles_y, 1},
                          .mipLevels = 1,
                          .arrayLayers = gpu.array_layers,
                          .samples = vk::SampleCountFlagBits::e1,
                          .tiling = vk::ImageTiling::eOptimal,
                          .usage = vk::ImageUsageFlagBits::eSampled | vk::ImageUsageFlagBits::eTransferDst});
  const vk::MemoryRequirements req = out.image.getMemoryRequirements();
  out.memory = vk::raii::DeviceMemory(
      ctx.device, vk::MemoryAllocateInfo{.allocationSize = req.size,
                                         .memoryTypeIndex = ctx.memory_type(req.memoryTypeBits,
                                                                            vk::MemoryPropertyFlagBits::eDeviceLocal)});
  out.image.bindMemory(*out.memory, 0);
  out.view = vk::raii::ImageView(
      ctx.device, vk::ImageViewCreateInfo{.image = *out.image,
                                          .viewType = vk::ImageViewType::e2DArray,
                                          .format = format,
                                          .subresourceRange = {.aspectMask = vk::ImageAspectFlagBits::eColor,
                                                               .baseMipLevel = 0,
                                                               .levelCount = 1,
                                                               .baseArrayLayer = 0,
                                                               .layerCount = gpu.array_layers}});

  // The blob goes up as stored; each camera layer is copied to its array layer and tile.
  Buffer staging = create_buffer(ctx, file.blob.size(), vk::BufferUsageFlagBits::eTransferSrc, true);
  std::memcpy(staging.mapped, file.blob.data(), file.blob.size());
  std::vector<vk::BufferImageCopy> copies;
  for (std::size_t k = 0; k < h.slabs.size(); ++k)
    for (std::uint64_t l = 0; l < g.layers(); ++l) {
      const std::uint64_t camera_layer = k * g.layers() + l;
      const std::uint32_t array_layer = std::uint32_t(camera_layer / tiles), tile = std::uint32_t(camera_layer % tiles);
      copies.push_back(vk::BufferImageCopy{.bufferOffset = region_of(h.slabs[k]).offset + l * layer_bytes,
                                           .imageSubresource = {.aspectMask = vk::ImageAspectFlagBits::eColor,
                                                                .mipLevel = 0,
                                                                .baseArrayLayer = array_layer,
                                                                .layerCount = 1},
                                           .imageOffset = {std::int32_t((tile % gpu.tiles_x) * std::uint32_t(g.nu)),
                                                           std::int32_t((tile / gpu.tiles_x) * std::uint32_t(g.nv)), 0},
                                           .imageExtent = {std::uint32_t(g.nu), std::uint32_t(g.nv), 1}});
    }
  ctx.run_once([&](const vk::raii::CommandBuffer& cmd) {
    image_barrier(cmd, *out.image, vk::ImageAspectFlagBits::eColor, vk::ImageLayout::eUndefined,
                  vk::ImageLayout::eTransferDstOptimal, vk::PipelineStageFlagBits2::eNone, vk::AccessFlagBits2::eNone,
                  vk::PipelineStageFlagBits2::eCopy, vk::AccessFlagBits2::eTransferWrite);
    cmd.copyBufferToImage(*staging.buffer, *out.image, vk::ImageLayout::eTransferDstOptimal, copies);
    image_barrier(cmd, *out.image, vk::ImageAspectFlagBits::eColor, vk::ImageLayout::eTransferDstOptimal,
                  vk::ImageLayout::eShaderReadOnlyOptimal, vk::PipelineStageFlagBits2::eCopy,
                  vk::AccessFlagBits2::eTransferWrite,
                  vk::PipelineStageFlagBits2::eFragmentShader | vk::PipelineStageFlagBits2::eComputeShader,
                  vk::AccessFlagBits2::eShaderSampledRead);
  });
  return out;
}

}  // namespace

LightFieldGpu upload_lightfield(const VulkanContext& ctx, const lightfield::LightFieldFile& file,
                                std::uint32_t max_array_layers) {
  const lightfield::LightFieldHeader& h = file.header;
  const lightfield::SlabGrid& g = h.grid;
  const bool blocks = lightfield::is_block_compressed(h.value_format);
  const vk::Format format = value_format(h.value_format);
  const vk::Format depth_format = blocks ? vk::Format::eBc4UnormBlock : vk::Format::eR16Sfloat;
  if (blocks && !ctx.block_compression)
    throw std::runtime_error(
        "light field: the device cannot sample block-compressed (BC) textures; bake with "
        "--format rgba16f");
  for (const vk::Format f : {format, depth_format}) {
    const vk::FormatProperties props = ctx.physical.getFormatProperties(f);
    if (!(props.optimalTilingFeatures & vk::FormatFeatureFlagBits::eSampledImageFilterLinear))
      throw std::runtime_error("light field: the device cannot filter " + lightfield::to_string(h.value_format) +
                               " textures");
  }
  const std::uint64_t camera_layers = std::uint64_t(h.slabs.size()) * g.layers();
  const vk::PhysicalDeviceLimits& limits = ctx.properties.limits;

  LightFieldGpu gpu;
  // More camera layers than array layers: put several side by side in each (tiles).
  const std::uint64_t max_layers =
      max_array_layers > 0 ? std::min(max_array_layers, limits.maxImageArrayLayers) : limits.maxImageArrayLayers;
  const std::uint64_t per_layer = (camera_layers + max_layers - 1) / max_layers;
  gpu.tiles_x = std::uint32_t(std::ceil(std::sqrt(double(per_layer))));
  gpu.tiles_y = std::uint32_t((per_layer + gpu.tiles_x - 1) / gpu.tiles_x);
  const std::uint32_t tiles = gpu.tiles_x * gpu.tiles_y;
  gpu.array_layers = std::uint32_t((camera_layers + tiles - 1) / tiles);
  const std::uint64_t width = std::uint64_t(g.nu) * gpu.tiles_x, height = std::uint64_t(g.nv) * gpu.tiles_y;
  if (width > limits.maxImageDimension2D || height > limits.maxImageDimension2D)
    throw std::runtime_error("light field: " + std::to_string(camera_layers) + " layers of " + std::to_string(g.nu) +
                             "x" + std::to_string(g.nv) + " do not fit the device's textures");
  gpu.values = upload_layers(ctx, file, gpu, format, lightfield::value_layer_bytes(h.value_format, g),
                             [](const lightfield::SlabHeader& s) { return s.value; });
  gpu.depths = upload_layers(ctx, file, gpu, depth_format, lightfield::depth_layer_bytes(h.value_format, g),
                             [](const lightfield::SlabHeader& s) { return s.depth; });
  gpu.values_sampler = make_sampler(ctx, vk::Filter::eLinear);

  // The slab table: a uniform buffer of vec4s (std140: 16 bytes each, as written).
  const std::vector<float> table = slab_table(h, gpu);
  gpu.table = upload_buffer(ctx, table.data(), table.size() * sizeof(float), vk::BufferUsageFlagBits::eUniformBuffer);
  return gpu;
}

namespace {

// Set 1: the values, the slab table, the depths (glsl/lightfield.frag).
constexpr DescriptorBinding kSampled{vk::DescriptorType::eCombinedImageSampler, vk::ShaderStageFlagBits::eFragment};
constexpr DescriptorBinding kSetBindings[] = {
    kSampled, {vk::DescriptorType::eUniformBuffer, vk::ShaderStageFlagBits::eFragment}, kSampled};

class LightFieldBinding : public ModeBinding {
 public:
  LightFieldGpu gpu;
  vk::raii::DescriptorPool pool{nullptr};
  vk::raii::DescriptorSet set{nullptr};
};

class LightFieldMode : public DisplayModeRenderer {
 public:
  explicit LightFieldMode(const ModeResources& r)
      : r_(r),
        set_layout_(create_set_layout(r.ctx, kSetBindings)),
        layout_(create_mesh_layout(r.ctx, r.layouts, *set_layout_)),
        plain_(pipelines("lightfield_opaque.frag")),
        overlay_(pipelines("lightfield_overlay_opaque.frag")) {}

  DisplayMode mode() const override { return DisplayMode::Lightfield; }

  std::unique_ptr<ModeBinding> prepare(const SceneObject& object) override {
    if (!object.lightfield) return nullptr;
    auto b = std::make_unique<LightFieldBinding>();
    b->gpu = upload_lightfield(r_.ctx, object.lightfield->file);
    b->pool = create_descriptor_pool(r_.ctx, {kSetBindings});
    b->set = allocate_set(r_.ctx, b->pool, set_layout_);
    DescriptorWriter(kSetBindings, *b->set)
        .image(*b->gpu.values_sampler, *b->gpu.values.view)
        .buffer(*b->gpu.table.buffer)
        .image(*b->gpu.values_sampler, *b->gpu.depths.view)
        .update(r_.ctx);
    return b;
  }

  void draw(const vk::raii::CommandBuffer& cmd, Pass pass, const ObjectDraw& object,
            const DrawContext& frame) const override {
    if (pass != Pass::Opaque) return;  // drawn opaque: the proxy's rasterisation gives the coverage
    const auto& b = static_cast<const LightFieldBinding&>(object.binding);
    cmd.bindPipeline(vk::PipelineBindPoint::eGraphics, frame.error_overlay ? *overlay_.opaque : *plain_.opaque);
    cmd.bindDescriptorSets(vk::PipelineBindPoint::eGraphics, *layout_, 1, *b.set, {});
    for (const MeshInstance& inst : object.model.instances) {
      MeshPush push = base_push(frame, inst);
      // The eye in the proxy's object space (where the slabs are), computed in double: the null
      // vector of the projection, (0, 0, 1, 0) in clip space.
      const glm::dvec4 eye = glm::inverse(frame.clip_from_world * inst.world) * glm::dvec4(0.0, 0.0, 1.0, 0.0);
      push.base_color = glm::vec4(glm::dvec3(eye) / eye.w, 1.0f);
      // Alpha below one half is a hole (what the samples that see the point say, e.g. an eroded
      // surface's); the rest is opaque.
      push.alpha = glm::vec4(0.5f, 0.5f, 1.0f, 0.0f);
      cmd.pushConstants<MeshPush>(*layout_, vk::ShaderStageFlagBits::eVertex | vk::ShaderStageFlagBits::eFragment, 0,
                                  push);
      // No back-face culling: rays of an open surface see its inside too.
      for (const GpuPrimitive& p : object.model.meshes[std::size_t(inst.mesh)]) draw_primitive(cmd, p, true);
    }
  }

 private:
  MeshPipelines pipelines(const char* fragment) const {
    MeshPipelineDesc d{"lightfield.vert", fragment, {}, r_.depth_format, r_.samples};
    d.layout = *layout_;
    return create_mesh_pipelines(r_.ctx, r_.layouts, d);
  }

  const ModeResources& r_;
  vk::raii::DescriptorSetLayout set_layout_;
  vk::raii::PipelineLayout layout_;
  MeshPipelines plain_, overlay_;
};

}  // namespace

std::unique_ptr<DisplayModeRenderer> create_lightfield_mode(const ModeResources& resources) {
  return std::make_unique<LightFieldMode>(resources);
}

}  // namespace render
