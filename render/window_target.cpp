#include "render/window_target.hpp"

#include "io/image_io.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace render {
namespace {

bool is_srgb(vk::Format f) { return f == vk::Format::eB8G8R8A8Srgb || f == vk::Format::eR8G8B8A8Srgb; }

}  // namespace

vk::SurfaceFormatKHR choose_surface_format(const VulkanContext& ctx) {
  const auto formats = ctx.physical.getSurfaceFormatsKHR(*ctx.surface);
  for (const auto& f : formats)
    if ((f.format == vk::Format::eB8G8R8A8Unorm || f.format == vk::Format::eR8G8B8A8Unorm) &&
        f.colorSpace == vk::ColorSpaceKHR::eSrgbNonlinear)
      return f;
  return formats.front();
}

vk::Format srgb_twin(vk::Format unorm) {
  switch (unorm) {
    case vk::Format::eB8G8R8A8Unorm:
      return vk::Format::eB8G8R8A8Srgb;
    case vk::Format::eR8G8B8A8Unorm:
      return vk::Format::eR8G8B8A8Srgb;
    default:
      return vk::Format::eUndefined;
  }
}

WindowTarget::WindowTarget(FrameRecorder& r, bool vsync, vk::Extent2D size) : r_(r) {
  const VulkanContext& ctx = r_.context();
  format_ = choose_surface_format(ctx);
  const auto modes = ctx.physical.getSurfacePresentModesKHR(*ctx.surface);
  auto has = [&](vk::PresentModeKHR m) { return std::find(modes.begin(), modes.end(), m) != modes.end(); };
  present_mode_ = vk::PresentModeKHR::eFifo;  // always available
  if (!vsync) {
    if (has(vk::PresentModeKHR::eMailbox))
      present_mode_ = vk::PresentModeKHR::eMailbox;
    else if (has(vk::PresentModeKHR::eImmediate))
      present_mode_ = vk::PresentModeKHR::eImmediate;
  }
  render_pass_ = create_output_render_pass(ctx, format_.format, vk::ImageLayout::ePresentSrcKHR);
  ui_pass_ = create_output_render_pass(ctx, format_.format, vk::ImageLayout::ePresentSrcKHR, true);
  composite_ = create_composite_pipelines(ctx, r_.layouts(), render_pass_);
  for (InFlight& f : frames_) {
    vk::raii::CommandBuffers buffers(
        ctx.device,
        vk::CommandBufferAllocateInfo{
            .commandPool = *ctx.command_pool, .level = vk::CommandBufferLevel::ePrimary, .commandBufferCount = 1});
    f.cmd = std::move(buffers.front());
    f.fence = vk::raii::Fence(ctx.device, vk::FenceCreateInfo{.flags = vk::FenceCreateFlagBits::eSignaled});
    f.acquired = vk::raii::Semaphore(ctx.device, vk::SemaphoreCreateInfo{});
  }
  create_swapchain(size);
}

WindowTarget::~WindowTarget() {
  if (*r_.context().device) r_.context().device.waitIdle();
}

void WindowTarget::create_swapchain(vk::Extent2D size) {
  const VulkanContext& ctx = r_.context();
  ctx.device.waitIdle();
  const vk::SurfaceCapabilitiesKHR caps = ctx.physical.getSurfaceCapabilitiesKHR(*ctx.surface);
  vk::Extent2D extent = caps.currentExtent;
  if (extent.width == 0xFFFFFFFFu) {
    extent.width = std::clamp(size.width, caps.minImageExtent.width, caps.maxImageExtent.width);
    extent.height = std::clamp(size.height, caps.minImageExtent.height, caps.maxImageExtent.height);
  }
  std::uint32_t count = std::max(caps.minImageCount + 1, 2u);
  if (caps.maxImageCount > 0) count = std::min(count, caps.maxImageCount);
  can_copy_ = bool(caps.supportedUsageFlags & vk::ImageUsageFlagBits::eTransferSrc);
  // The frame's colour image has the swapchain's bytes in sRGB encoding (renderer.cpp), so a copy
  // is the whole output pass when nothing translucent is shown.
  can_copy_in_ = bool(caps.supportedUsageFlags & vk::ImageUsageFlagBits::eTransferDst) &&
                 srgb_twin(format_.format) == r_.layouts().scene_color_format;
  vk::ImageUsageFlags usage = vk::ImageUsageFlagBits::eColorAttachment;
  if (can_copy_) usage |= vk::ImageUsageFlagBits::eTransferSrc;
  if (can_copy_in_) usage |= vk::ImageUsageFlagBits::eTransferDst;
  vk::CompositeAlphaFlagBitsKHR alpha = vk::CompositeAlphaFlagBitsKHR::eOpaque;
  if (!(caps.supportedCompositeAlpha & alpha))
    for (auto a : {vk::CompositeAlphaFlagBitsKHR::eInherit, vk::CompositeAlphaFlagBitsKHR::ePreMultiplied,
                   vk::CompositeAlphaFlagBitsKHR::ePostMultiplied})
      if (caps.supportedCompositeAlpha & a) {
        alpha = a;
        break;
      }
  const vk::SwapchainCreateInfoKHR info{.surface = *ctx.surface,
                                        .minImageCount = count,
                                        .imageFormat = format_.format,
                                        .imageColorSpace = format_.colorSpace,
                                        .imageExtent = extent,
                                        .imageArrayLayers = 1,
                                        .imageUsage = usage,
                                        .imageSharingMode = vk::SharingMode::eExclusive,
                                        .preTransform = caps.currentTransform,
                                        .compositeAlpha = alpha,
                                        .presentMode = present_mode_,
                                        .clipped = VK_TRUE,
                                        .oldSwapchain = *swapchain_};
  framebuffers_.clear();
  views_.clear();
  vk::raii::SwapchainKHR next(ctx.device, info);
  swapchain_ = std::move(next);
  extent_ = extent;
  images_ = swapchain_.getImages();
  for (vk::Image image : images_) {
    views_.emplace_back(ctx.device,
                        vk::ImageViewCreateInfo{.image = image,
                                                .viewType = vk::ImageViewType::e2D,
                                                .format = format_.format,
                                                .subresourceRange = {.aspectMask = vk::ImageAspectFlagBits::eColor,
                                                                     .baseMipLevel = 0,
                                                                     .levelCount = 1,
                                                                     .baseArrayLayer = 0,
                                                                     .layerCount = 1}});
    const vk::ImageView view = *views_.back();
    framebuffers_.emplace_back(ctx.device, vk::FramebufferCreateInfo{.renderPass = *render_pass_,
                                                                     .attachmentCount = 1,
                                                                     .pAttachments = &view,
                                                                     .width = extent.width,
                                                                     .height = extent.height,
                                                                     .layers = 1});
  }
  rendered_.clear();
  for (std::size_t i = 0; i < images_.size(); ++i) rendered_.emplace_back(ctx.device, vk::SemaphoreCreateInfo{});
  if (!target_ || target_->extent != extent) target_ = r_.create_frame_target(extent);
  if (can_copy_)
    screenshot_buffer_ = create_buffer(ctx, vk::DeviceSize(extent.width) * extent.height * 4,
                                       vk::BufferUsageFlagBits::eTransferDst, true);
  r_.set_ui_image_count(std::uint32_t(images_.size()));
  rebuild_ = false;
}

WindowFrameResult WindowTarget::draw(const FrameView& view, vk::Extent2D size,
                                     const std::filesystem::path* screenshot) {
  const VulkanContext& ctx = r_.context();
  if (size.width == 0 || size.height == 0) return {};  // minimised
  if (rebuild_ || size != extent_) create_swapchain(size);

  InFlight& f = frames_[frame_];
  if (ctx.device.waitForFences(*f.fence, VK_TRUE, UINT64_MAX) != vk::Result::eSuccess)
    throw std::runtime_error("waiting for a frame failed");
  if (r_.any_translucent(view)) r_.collect_overflow(*target_);  // approximate with frames in flight

  std::uint32_t index = 0;
  try {
    const auto [result, i] = swapchain_.acquireNextImage(UINT64_MAX, *f.acquired, nullptr);
    if (result == vk::Result::eSuboptimalKHR) rebuild_ = true;  // still usable for this frame
    index = i;
  } catch (const vk::OutOfDateKHRError&) {
    create_swapchain(size);
    return {};
  }
  ctx.device.resetFences(*f.fence);

  const bool translucent = r_.any_translucent(view);
  const bool copy = can_copy_in_ && !r_.needs_composite(view);
  const bool shoot = screenshot && can_copy_;
  const vk::raii::CommandBuffer& cmd = f.cmd;
  cmd.reset();
  cmd.begin(vk::CommandBufferBeginInfo{.flags = vk::CommandBufferUsageFlagBits::eOneTimeSubmit});
  r_.record_scene(cmd, *target_, view, translucent, copy ? SceneOutput::Copy : SceneOutput::Composite);
  if (copy) {
    const vk::Image image = images_[index];
    const auto aspect = vk::ImageAspectFlagBits::eColor;
    // The acquire semaphore is waited for at colour output and transfer (submit below).
    image_barrier(cmd, image, aspect, vk::ImageLayout::eUndefined, vk::ImageLayout::eTransferDstOptimal,
                  vk::PipelineStageFlagBits2::eColorAttachmentOutput | vk::PipelineStageFlagBits2::eCopy,
                  vk::AccessFlagBits2::eNone, vk::PipelineStageFlagBits2::eCopy, vk::AccessFlagBits2::eTransferWrite);
    const vk::ImageSubresourceLayers layers{.aspectMask = aspect, .mipLevel = 0, .baseArrayLayer = 0, .layerCount = 1};
    cmd.copyImage(*target_->color.image, vk::ImageLayout::eTransferSrcOptimal, image,
                  vk::ImageLayout::eTransferDstOptimal,
                  vk::ImageCopy{.srcSubresource = layers,
                                .srcOffset = {0, 0, 0},
                                .dstSubresource = layers,
                                .dstOffset = {0, 0, 0},
                                .extent = {extent_.width, extent_.height, 1}});
    image_barrier(cmd, image, aspect, vk::ImageLayout::eTransferDstOptimal, vk::ImageLayout::eColorAttachmentOptimal,
                  vk::PipelineStageFlagBits2::eCopy, vk::AccessFlagBits2::eTransferWrite,
                  vk::PipelineStageFlagBits2::eColorAttachmentOutput,
                  vk::AccessFlagBits2::eColorAttachmentRead | vk::AccessFlagBits2::eColorAttachmentWrite);
    r_.record_ui_pass(cmd, *ui_pass_, *framebuffers_[index], extent_);
  } else {
    r_.record_output(cmd, *target_, *render_pass_, *framebuffers_[index], composite_,
                     is_srgb(format_.format) ? kOutputFormatIsSrgb : 0u, translucent, true);
  }
  if (shoot) {
    const vk::Image image = images_[index];
    const auto aspect = vk::ImageAspectFlagBits::eColor;
    image_barrier(cmd, image, aspect, vk::ImageLayout::ePresentSrcKHR, vk::ImageLayout::eTransferSrcOptimal,
                  vk::PipelineStageFlagBits2::eColorAttachmentOutput, vk::AccessFlagBits2::eColorAttachmentWrite,
                  vk::PipelineStageFlagBits2::eCopy, vk::AccessFlagBits2::eTransferRead);
    const vk::BufferImageCopy copy{
        .imageSubresource = {.aspectMask = aspect, .mipLevel = 0, .baseArrayLayer = 0, .layerCount = 1},
        .imageExtent = {extent_.width, extent_.height, 1}};
    cmd.copyImageToBuffer(image, vk::ImageLayout::eTransferSrcOptimal, *screenshot_buffer_.buffer, copy);
    image_barrier(cmd, image, aspect, vk::ImageLayout::eTransferSrcOptimal, vk::ImageLayout::ePresentSrcKHR,
                  vk::PipelineStageFlagBits2::eCopy, vk::AccessFlagBits2::eNone,
                  vk::PipelineStageFlagBits2::eBottomOfPipe, vk::AccessFlagBits2::eNone);
    memory_barrier(cmd, vk::PipelineStageFlagBits2::eCopy, vk::AccessFlagBits2::eTransferWrite,
                   vk::PipelineStageFlagBits2::eHost, vk::AccessFlagBits2::eHostRead);
  }
  cmd.end();

  const vk::PipelineStageFlags wait_stage =
      vk::PipelineStageFlagBits::eColorAttachmentOutput | vk::PipelineStageFlagBits::eTransfer;
  const vk::Semaphore wait = *f.acquired;
  const vk::Semaphore signal = *rendered_[index];
  const vk::CommandBuffer raw = *cmd;
  ctx.queue.submit(vk::SubmitInfo{.waitSemaphoreCount = 1,
                                  .pWaitSemaphores = &wait,
                                  .pWaitDstStageMask = &wait_stage,
                                  .commandBufferCount = 1,
                                  .pCommandBuffers = &raw,
                                  .signalSemaphoreCount = 1,
                                  .pSignalSemaphores = &signal},
                   *f.fence);

  WindowFrameResult result;
  try {
    const vk::SwapchainKHR sc = *swapchain_;
    const vk::Result present = ctx.queue.presentKHR(vk::PresentInfoKHR{.waitSemaphoreCount = 1,
                                                                       .pWaitSemaphores = &signal,
                                                                       .swapchainCount = 1,
                                                                       .pSwapchains = &sc,
                                                                       .pImageIndices = &index});
    if (present == vk::Result::eSuboptimalKHR) rebuild_ = true;
    result.presented = true;
  } catch (const vk::OutOfDateKHRError&) {
    rebuild_ = true;
  }
  frame_ = (frame_ + 1) % kFramesInFlight;

  if (shoot) {
    if (ctx.device.waitForFences(*f.fence, VK_TRUE, UINT64_MAX) != vk::Result::eSuccess)
      throw std::runtime_error("waiting for a screenshot failed");
    save_screenshot(*screenshot);
    result.screenshot_written = true;
  } else if (screenshot) {
    throw std::runtime_error("this swapchain does not allow screenshots (no TRANSFER_SRC usage)");
  }
  return result;
}

void WindowTarget::save_screenshot(const std::filesystem::path& path) const {
  std::vector<std::uint8_t> rgba(std::size_t(extent_.width) * extent_.height * 4);
  std::memcpy(rgba.data(), screenshot_buffer_.mapped, rgba.size());
  const bool bgra = format_.format == vk::Format::eB8G8R8A8Unorm || format_.format == vk::Format::eB8G8R8A8Srgb;
  for (std::size_t i = 0; i < rgba.size(); i += 4) {
    if (bgra) std::swap(rgba[i], rgba[i + 2]);
    rgba[i + 3] = 255;  // what the window shows is opaque
  }
  io::write_png(path, int(extent_.width), int(extent_.height), 4, rgba);
}

}  // namespace render
