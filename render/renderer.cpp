#include "render/renderer.hpp"

#include "render/renderer_impl.hpp"
#include "render/ui_layer.hpp"
#include "render/window_target.hpp"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace render {
namespace {

vk::raii::CommandBuffer allocate_command_buffer(const VulkanContext& ctx) {
  vk::raii::CommandBuffers buffers(ctx.device, vk::CommandBufferAllocateInfo{.commandPool = *ctx.command_pool,
                                                                             .level = vk::CommandBufferLevel::ePrimary,
                                                                             .commandBufferCount = 1});
  return std::move(buffers.front());
}

// The frame's colour image: the sRGB twin of the window's swapchain format, so a frame without
// translucency is copied into the swapchain image as it is; R8G8B8A8 sRGB offscreen.
vk::Format scene_color_format(const VulkanContext& ctx) {
  if (*ctx.surface) {
    const vk::Format twin = srgb_twin(choose_surface_format(ctx).format);
    using F = vk::FormatFeatureFlagBits;
    const vk::FormatFeatureFlags needed = F::eColorAttachment | F::eSampledImage | F::eTransferSrc;
    if (twin != vk::Format::eUndefined &&
        (ctx.physical.getFormatProperties(twin).optimalTilingFeatures & needed) == needed)
      return twin;
  }
  return vk::Format::eR8G8B8A8Srgb;
}

// Multisampling when not asked for: 4x on GPUs; none on CPU devices (lavapipe), where every
// sample is rasterised, depth-tested and stored by the same cores that shade, and the resolve
// reads all of them again: 4x costs about 3x the frame time there (renderer README).
int default_samples(const VulkanContext& ctx) {
  return ctx.properties.deviceType == vk::PhysicalDeviceType::eCpu ? 1 : 4;
}

ContextOptions context_options(const RendererOptions& o) {
  ContextOptions c;
  c.validation = o.validation;
  c.instance_extensions = o.instance_extensions;
  c.create_surface = o.create_surface;
  c.device_filter = o.device_filter;
  return c;
}

}  // namespace

Renderer::Impl::Impl(const RendererOptions& o)
    : options(o), ctx(context_options(o)), layouts_(create_pipeline_layouts(ctx, scene_color_format(ctx))) {
  if (o.oit_layers < 1 || o.oit_layers > kMaxOitLayers)
    throw std::invalid_argument("translucent layers must be between 1 and " + std::to_string(kMaxOitLayers));
  depth_format = ctx.depth_format();
  samples = ctx.supported_samples(o.samples > 0 ? o.samples : default_samples(ctx));
  Image one_white{1, 1, 4, {1.0f, 1.0f, 1.0f, 1.0f}};
  white = upload_texture(ctx, {one_white}, vk::Format::eR8G8B8A8Srgb);
  Image one_zero{1, 1, 1, {0.0f}};
  zero = upload_texture(ctx, {one_zero}, vk::Format::eR32Sfloat);
  default_sampler = create_sampler(ctx, Sampler{});
  mode_resources =
      std::make_unique<ModeResources>(ModeResources{ctx, layouts_, depth_format, samples, white, zero, *default_sampler,
                                                    [this](const std::string& text) { warn(text); }});
  modes = create_display_modes(*mode_resources);

  offscreen_pass = create_output_render_pass(ctx, vk::Format::eR8G8B8A8Unorm, vk::ImageLayout::eTransferSrcOptimal);
  offscreen_composite = create_composite_pipelines(ctx, layouts_, offscreen_pass);
  offscreen_cmd = allocate_command_buffer(ctx);
  offscreen_fence = vk::raii::Fence(ctx.device, vk::FenceCreateInfo{});
  if (ctx.properties.limits.timestampComputeAndGraphics)
    timestamps = vk::raii::QueryPool(ctx.device,
                                     vk::QueryPoolCreateInfo{.queryType = vk::QueryType::eTimestamp, .queryCount = 5});
}

Renderer::Impl::~Impl() {
  if (*ctx.device) ctx.device.waitIdle();
}

void Renderer::Impl::warn(const std::string& text) {
  warnings.push_back(text);
  std::fprintf(stderr, "render: warning: %s\n", text.c_str());
}

DisplayModeRenderer* Renderer::Impl::mode_renderer(DisplayMode mode) const {
  for (const auto& m : modes)
    if (m->mode() == mode) return m.get();
  return nullptr;
}

DisplayMode Renderer::Impl::shown_mode(std::size_t i, const FrameView& view) const {
  const GpuObject& o = objects[i];
  if (i < view.modes.size() && o.bindings.count(view.modes[i])) return view.modes[i];
  return o.default_mode;
}

std::uint32_t Renderer::Impl::oit_layers_needed() const {
  for (const GpuObject& o : objects)
    for (const auto& [mode, translucent] : o.translucent)
      if (translucent) return std::uint32_t(options.oit_layers);
  return 1;
}

bool Renderer::Impl::any_translucent(const FrameView& view) const {
  for (std::size_t i = 0; i < objects.size(); ++i)
    if (objects[i].translucent.at(shown_mode(i, view))) return true;
  return false;
}

bool Renderer::Impl::needs_composite(const FrameView& view) const {
  return view.background.a < 1.0f || any_translucent(view);
}

void Renderer::Impl::record_scene(const vk::raii::CommandBuffer& cmd, FrameTarget& t, const FrameView& view,
                                  bool translucent, SceneOutput output, const vk::raii::QueryPool* timestamps) const {
  using S = vk::PipelineStageFlagBits2;
  using A = vk::AccessFlagBits2;
  using L = vk::ImageLayout;
  const vk::Extent2D ext = t.extent;
  const auto depth_aspect = vk::ImageAspectFlagBits::eDepth;
  const auto color_aspect = vk::ImageAspectFlagBits::eColor;
  const vk::PipelineStageFlags2 depth_stages = S::eEarlyFragmentTests | S::eLateFragmentTests;
  const vk::AccessFlags2 depth_access = A::eDepthStencilAttachmentRead | A::eDepthStencilAttachmentWrite;
  // A depth resolve writes in the colour-output stage; cover both ways the depth image is written.
  const vk::PipelineStageFlags2 depth_write_stages = depth_stages | S::eColorAttachmentOutput;
  const vk::AccessFlags2 depth_write_access = depth_access | A::eColorAttachmentWrite;

  // 1. Empty the k-buffer (after the previous frame's composite has read it).
  if (translucent) {
    memory_barrier(cmd, S::eFragmentShader, A::eShaderStorageRead | A::eShaderStorageWrite, S::eClear,
                   A::eTransferWrite);
    cmd.fillBuffer(*t.oit_counts.buffer, 0, VK_WHOLE_SIZE, 0);
    cmd.fillBuffer(*t.oit_overflow.buffer, 0, VK_WHOLE_SIZE, 0);
    memory_barrier(cmd, S::eClear, A::eTransferWrite, S::eFragmentShader,
                   A::eShaderStorageRead | A::eShaderStorageWrite);
  }

  // 2. Attachments start undefined each frame (their old contents are not needed; the previous
  // frame's readers, the composite shader or a copy, finish first).
  image_barrier(cmd, *t.color.image, color_aspect, L::eUndefined, L::eColorAttachmentOptimal,
                S::eFragmentShader | S::eCopy, A::eNone, S::eColorAttachmentOutput, A::eColorAttachmentWrite);
  image_barrier(cmd, *t.depth.image, depth_aspect, L::eUndefined, L::eDepthStencilAttachmentOptimal,
                depth_write_stages | S::eFragmentShader, A::eNone, depth_write_stages, depth_write_access);
  if (t.multisampled()) {
    image_barrier(cmd, *t.color_ms.image, color_aspect, L::eUndefined, L::eColorAttachmentOptimal,
                  S::eColorAttachmentOutput, A::eNone, S::eColorAttachmentOutput, A::eColorAttachmentWrite);
    image_barrier(cmd, *t.depth_ms.image, depth_aspect, L::eUndefined, L::eDepthStencilAttachmentOptimal, depth_stages,
                  A::eNone, depth_stages, depth_access);
  }

  // Camera: clip planes around the scene's bounding sphere.
  double near_plane = 0.01, far_plane = 100.0;
  if (!bounds.empty()) view.camera.clip_planes(bounds.centre(), bounds.radius(), near_plane, far_plane);
  DrawContext frame;
  frame.clip_from_world =
      view.camera.projection(double(ext.width) / double(ext.height), near_plane, far_plane) * view.camera.view();
  frame.width = ext.width;
  frame.oit_layers = t.oit_layers;
  frame.error_overlay = view.error_overlay;
  frame.error_range_log2 = view.error_range_log2;
  frame.frame_set = *t.frame_set;
  frame.layout = *layouts_.mesh;
  frame.eye = view.camera.eye();
  frame.lights = &view.lights;
  for (const auto& m : modes) m->record_frame_setup(cmd, frame);

  const vk::Viewport viewport{
      .x = 0.0f, .y = 0.0f, .width = float(ext.width), .height = float(ext.height), .minDepth = 0.0f, .maxDepth = 1.0f};
  const vk::Rect2D area{.offset = {0, 0}, .extent = ext};
  auto draw_all = [&](Pass pass) {
    cmd.setViewport(0, viewport);
    cmd.setScissor(0, area);
    cmd.bindDescriptorSets(vk::PipelineBindPoint::eGraphics, *layouts_.mesh, 0, *t.frame_set, {});
    for (std::size_t i = 0; i < objects.size(); ++i) {
      const GpuObject& o = objects[i];
      const DisplayMode mode = shown_mode(i, view);
      const ObjectDraw draw{o.model, *o.bindings.at(mode), o.translucent.at(mode), o.max_error};
      mode_renderer(mode)->draw(cmd, pass, draw, frame);
    }
  };

  // 3. Opaque pass: multisampled, resolved into the single-sampled colour (average) and depth
  // (sample 0) that the later passes read.
  const glm::vec4 bg = view.background;
  const vk::ClearValue clear_color{
      .color = {.float32 = std::array<float, 4>{bg.r * bg.a, bg.g * bg.a, bg.b * bg.a, bg.a}}};
  const vk::ClearValue clear_depth{.depthStencil = {.depth = 1.0f, .stencil = 0}};
  const bool ms = t.multisampled();
  const vk::RenderingAttachmentInfo color_att{
      .imageView = ms ? *t.color_ms.view : *t.color.view,
      .imageLayout = L::eColorAttachmentOptimal,
      .resolveMode = ms ? vk::ResolveModeFlagBits::eAverage : vk::ResolveModeFlagBits::eNone,
      .resolveImageView = ms ? *t.color.view : vk::ImageView{},
      .resolveImageLayout = L::eColorAttachmentOptimal,
      .loadOp = vk::AttachmentLoadOp::eClear,
      .storeOp = ms ? vk::AttachmentStoreOp::eDontCare : vk::AttachmentStoreOp::eStore,
      .clearValue = clear_color};
  // The single-sample depth is only read by the translucent pass: resolve or store it only then.
  const bool resolve_depth = ms && translucent;
  const vk::RenderingAttachmentInfo depth_att{
      .imageView = ms ? *t.depth_ms.view : *t.depth.view,
      .imageLayout = L::eDepthStencilAttachmentOptimal,
      .resolveMode = resolve_depth ? vk::ResolveModeFlagBits::eSampleZero : vk::ResolveModeFlagBits::eNone,
      .resolveImageView = resolve_depth ? *t.depth.view : vk::ImageView{},
      .resolveImageLayout = L::eDepthStencilAttachmentOptimal,
      .loadOp = vk::AttachmentLoadOp::eClear,
      .storeOp = ms || !translucent ? vk::AttachmentStoreOp::eDontCare : vk::AttachmentStoreOp::eStore,
      .clearValue = clear_depth};
  cmd.beginRendering(vk::RenderingInfo{.renderArea = area,
                                       .layerCount = 1,
                                       .viewMask = 0,
                                       .colorAttachmentCount = 1,
                                       .pColorAttachments = &color_att,
                                       .pDepthAttachment = &depth_att});
  draw_all(Pass::Opaque);
  cmd.endRendering();
  if (timestamps) cmd.writeTimestamp2(S::eAllCommands, **timestamps, 1);

  // 4. Translucent pass: single-sampled, no attachments; fragments in front of the opaque depth
  // (read as a texture) go to the k-buffer.
  if (translucent) {
    image_barrier(cmd, *t.depth.image, depth_aspect, L::eDepthStencilAttachmentOptimal, L::eDepthStencilReadOnlyOptimal,
                  depth_write_stages, depth_write_access, S::eFragmentShader, A::eShaderSampledRead);
    cmd.beginRendering(vk::RenderingInfo{.renderArea = area, .layerCount = 1, .viewMask = 0});
    draw_all(Pass::Translucent);
    cmd.endRendering();
    memory_barrier(cmd, S::eFragmentShader, A::eShaderStorageWrite, S::eFragmentShader, A::eShaderStorageRead);
  }

  if (timestamps) cmd.writeTimestamp2(S::eAllCommands, **timestamps, 2);

  // 5. The composite shader reads the opaque colour, or it is copied out.
  if (output == SceneOutput::Composite)
    image_barrier(cmd, *t.color.image, color_aspect, L::eColorAttachmentOptimal, L::eShaderReadOnlyOptimal,
                  S::eColorAttachmentOutput, A::eColorAttachmentWrite, S::eFragmentShader, A::eShaderSampledRead);
  else
    image_barrier(cmd, *t.color.image, color_aspect, L::eColorAttachmentOptimal, L::eTransferSrcOptimal,
                  S::eColorAttachmentOutput, A::eColorAttachmentWrite, S::eCopy, A::eTransferRead);
}

void Renderer::Impl::record_output(const vk::raii::CommandBuffer& cmd, const FrameTarget& t, vk::RenderPass pass,
                                   vk::Framebuffer framebuffer, const CompositePipelines& composite,
                                   std::uint32_t output_flags, bool translucent, bool with_ui) const {
  const vk::Rect2D area{.offset = {0, 0}, .extent = t.extent};
  cmd.beginRenderPass(vk::RenderPassBeginInfo{.renderPass = pass, .framebuffer = framebuffer, .renderArea = area},
                      vk::SubpassContents::eInline);
  cmd.bindPipeline(vk::PipelineBindPoint::eGraphics, composite.get(translucent));
  cmd.setViewport(0, vk::Viewport{.x = 0.0f,
                                  .y = 0.0f,
                                  .width = float(t.extent.width),
                                  .height = float(t.extent.height),
                                  .minDepth = 0.0f,
                                  .maxDepth = 1.0f});
  cmd.setScissor(0, area);
  cmd.bindDescriptorSets(vk::PipelineBindPoint::eGraphics, *layouts_.composite, 0, *t.composite_set, {});
  const CompositePush push{glm::uvec4(t.extent.width, t.oit_layers, 0u, output_flags)};
  cmd.pushConstants<CompositePush>(*layouts_.composite, vk::ShaderStageFlagBits::eFragment, 0, push);
  cmd.draw(3, 1, 0, 0);
  if (with_ui && ui) ui->record(cmd);
  cmd.endRenderPass();
}

void Renderer::Impl::record_ui_pass(const vk::raii::CommandBuffer& cmd, vk::RenderPass pass,
                                    vk::Framebuffer framebuffer, vk::Extent2D extent) const {
  cmd.beginRenderPass(
      vk::RenderPassBeginInfo{
          .renderPass = pass, .framebuffer = framebuffer, .renderArea = {.offset = {0, 0}, .extent = extent}},
      vk::SubpassContents::eInline);
  if (ui) ui->record(cmd);
  cmd.endRenderPass();
}

std::unique_ptr<FrameTarget> Renderer::Impl::create_frame_target(vk::Extent2D extent) const {
  return std::make_unique<FrameTarget>(ctx, layouts_, extent, samples, depth_format, oit_layers_needed());
}

void Renderer::Impl::set_ui_image_count(std::uint32_t count) {
  if (ui) ui->set_image_count(count);
}

void Renderer::Impl::collect_overflow(FrameTarget& t) {
  std::uint32_t dropped = 0;
  std::memcpy(&dropped, t.oit_overflow.mapped, sizeof dropped);
  overflow_total += dropped;
}

// ---------------------------------------------------------------------------------------------

Renderer::Renderer(const RendererOptions& options) : impl_(std::make_unique<Impl>(options)) {}
Renderer::~Renderer() = default;

std::string Renderer::device_name() const { return impl_->ctx.properties.deviceName.data(); }

std::string Renderer::device_type() const {
  switch (impl_->ctx.properties.deviceType) {
    case vk::PhysicalDeviceType::eDiscreteGpu:
      return "discrete GPU";
    case vk::PhysicalDeviceType::eIntegratedGpu:
      return "integrated GPU";
    case vk::PhysicalDeviceType::eVirtualGpu:
      return "virtual GPU";
    case vk::PhysicalDeviceType::eCpu:
      return "CPU";
    default:
      return "other";
  }
}

int Renderer::samples() const { return int(impl_->samples); }
bool Renderer::validation_enabled() const { return impl_->ctx.validation; }
std::size_t Renderer::validation_messages() const { return impl_->ctx.message_count(); }
std::uint64_t Renderer::oit_overflow() const { return impl_->overflow_total; }
std::vector<std::string> Renderer::warnings() const { return impl_->warnings; }

void Renderer::load(const ViewScene& scene) {
  Impl& r = *impl_;
  r.ctx.device.waitIdle();
  r.objects.clear();
  r.offscreen_target.reset();  // the k-buffer size depends on the scene
  if (r.window) r.window->scene_changed();
  r.bounds = scene.bounds;
  for (const SceneObject& o : scene.objects) {
    GpuObject g;
    g.name = o.name;
    g.model = upload_model(r.ctx, o.model);
    g.max_error = o.texture ? o.texture->max_error : 0.0f;
    for (DisplayMode m : o.available_modes()) {
      DisplayModeRenderer* renderer = r.mode_renderer(m);
      if (!renderer) continue;
      std::unique_ptr<ModeBinding> binding = renderer->prepare(o);
      if (!binding) continue;
      g.bindings.emplace(m, std::move(binding));
      g.translucent[m] = o.translucent(m);
    }
    if (g.bindings.empty()) throw std::runtime_error(o.name + ": no display mode can show this object");
    g.default_mode = g.bindings.count(o.display) ? o.display : g.bindings.begin()->first;
    r.objects.push_back(std::move(g));
  }
}

std::vector<DisplayMode> Renderer::object_modes(std::size_t object) const {
  const GpuObject& o = impl_->objects.at(object);
  std::vector<DisplayMode> out{o.default_mode};
  for (const auto& [mode, binding] : o.bindings)
    if (mode != o.default_mode) out.push_back(mode);
  return out;
}

DisplayMode Renderer::shown_mode(std::size_t object, const FrameView& view) const {
  return impl_->shown_mode(object, view);
}

RgbaImage Renderer::render_offscreen(const FrameView& view, int width, int height) {
  Impl& r = *impl_;
  if (width <= 0 || height <= 0) throw std::invalid_argument("image size must be positive");
  const vk::Extent2D ext{std::uint32_t(width), std::uint32_t(height)};
  if (!r.offscreen_target || r.offscreen_target->extent != ext) {
    r.ctx.device.waitIdle();
    r.offscreen_target = r.create_frame_target(ext);
    r.offscreen_output = std::make_unique<OffscreenOutput>(r.ctx, ext, r.offscreen_pass);
  }
  FrameTarget& t = *r.offscreen_target;
  OffscreenOutput& out = *r.offscreen_output;
  const bool translucent = r.any_translucent(view);
  const bool composite = r.needs_composite(view);
  r.composited = composite;

  const vk::raii::CommandBuffer& cmd = r.offscreen_cmd;
  cmd.reset();
  cmd.begin(vk::CommandBufferBeginInfo{.flags = vk::CommandBufferUsageFlagBits::eOneTimeSubmit});
  const vk::raii::QueryPool* timestamps = *r.timestamps ? &r.timestamps : nullptr;
  if (timestamps) {
    cmd.resetQueryPool(*r.timestamps, 0, 5);
    cmd.writeTimestamp2(vk::PipelineStageFlagBits2::eAllCommands, *r.timestamps, 0);
  }
  r.record_scene(cmd, t, view, translucent, composite ? SceneOutput::Composite : SceneOutput::Copy, timestamps);
  if (composite)
    r.record_output(cmd, t, *r.offscreen_pass, *out.framebuffer, r.offscreen_composite, kOutputStraightAlpha,
                    translucent, false);
  if (timestamps) cmd.writeTimestamp2(vk::PipelineStageFlagBits2::eAllCommands, *r.timestamps, 3);
  // Without the composite pass the frame's colour image is the output (8-bit sRGB, opaque).
  const vk::BufferImageCopy copy{.imageSubresource = {.aspectMask = vk::ImageAspectFlagBits::eColor,
                                                      .mipLevel = 0,
                                                      .baseArrayLayer = 0,
                                                      .layerCount = 1},
                                 .imageExtent = {ext.width, ext.height, 1}};
  cmd.copyImageToBuffer(composite ? *out.image.image : *t.color.image, vk::ImageLayout::eTransferSrcOptimal,
                        *out.readback.buffer, copy);
  memory_barrier(cmd, vk::PipelineStageFlagBits2::eCopy, vk::AccessFlagBits2::eTransferWrite,
                 vk::PipelineStageFlagBits2::eHost, vk::AccessFlagBits2::eHostRead);
  if (timestamps) cmd.writeTimestamp2(vk::PipelineStageFlagBits2::eAllCommands, *r.timestamps, 4);
  cmd.end();
  r.ctx.device.resetFences(*r.offscreen_fence);
  const vk::CommandBuffer raw = *cmd;
  r.ctx.queue.submit(vk::SubmitInfo{.commandBufferCount = 1, .pCommandBuffers = &raw}, *r.offscreen_fence);
  if (r.ctx.device.waitForFences(*r.offscreen_fence, VK_TRUE, UINT64_MAX) != vk::Result::eSuccess)
    throw std::runtime_error("waiting for an offscreen frame failed");
  if (translucent) r.collect_overflow(t);
  if (timestamps) {
    const auto [result, ticks] =
        r.timestamps.getResults<std::uint64_t>(0, 5, 5 * sizeof(std::uint64_t), sizeof(std::uint64_t),
                                               vk::QueryResultFlagBits::e64 | vk::QueryResultFlagBits::eWait);
    const double ms_per_tick = double(r.ctx.properties.limits.timestampPeriod) * 1e-6;
    auto span = [&](int a, int b) { return double(ticks[std::size_t(b)] - ticks[std::size_t(a)]) * ms_per_tick; };
    r.pass_times = PassTimes{span(0, 1), span(1, 2), span(2, 3), span(3, 4)};
  }

  RgbaImage image;
  image.width = width;
  image.height = height;
  const auto* mapped = static_cast<const std::uint8_t*>(out.readback.mapped);
  image.pixels.assign(mapped, mapped + std::size_t(width) * std::size_t(height) * 4);  // one pass, no zero fill
  if (!composite && r.layouts_.scene_color_format == vk::Format::eB8G8R8A8Srgb)
    for (std::size_t i = 0; i < image.pixels.size(); i += 4) std::swap(image.pixels[i], image.pixels[i + 2]);
  return image;
}

PassTimes Renderer::last_pass_times() const { return impl_->pass_times; }
bool Renderer::last_frame_composited() const { return impl_->composited; }

void Renderer::init_ui(int width, int height) {
  Impl& r = *impl_;
  if (!*r.ctx.surface) throw std::logic_error("init_ui needs a window (RendererOptions::create_surface)");
  if (!r.window)
    r.window = std::make_unique<WindowTarget>(
        r, r.options.vsync, vk::Extent2D{std::uint32_t(std::max(width, 1)), std::uint32_t(std::max(height, 1))});
  r.ui = std::make_unique<UiLayer>(r.ctx, r.window->render_pass(), r.window->image_count());
}

void Renderer::begin_ui_frame() {
  if (impl_->ui) impl_->ui->new_frame();
}

void Renderer::shutdown_ui() {
  wait_idle();
  impl_->ui.reset();
}

WindowFrameResult Renderer::draw_window_frame(const FrameView& view, int width, int height,
                                              const std::filesystem::path* screenshot) {
  Impl& r = *impl_;
  if (!*r.ctx.surface) throw std::logic_error("draw_window_frame needs RendererOptions::create_surface");
  const vk::Extent2D size{std::uint32_t(std::max(width, 0)), std::uint32_t(std::max(height, 0))};
  if (!r.window) {
    if (size.width == 0 || size.height == 0) return {};
    r.window = std::make_unique<WindowTarget>(r, r.options.vsync, size);
  }
  return r.window->draw(view, size, screenshot);
}

void Renderer::wait_idle() { impl_->ctx.device.waitIdle(); }

}  // namespace render
