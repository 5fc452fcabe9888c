// Instance, debug messenger, physical device choice, logical device and queue: everything the rest
// of the renderer shares. Internal to render/ (includes vulkan_raii.hpp).
#pragma once

#include <vulkan/vulkan_raii.hpp>

#include <atomic>
#include <functional>
#include <string>
#include <vector>

namespace render {

struct ContextOptions {
  bool validation = false;                                 // enable VK_LAYER_KHRONOS_validation + messenger
  std::vector<std::string> instance_extensions;            // e.g. the window system's surface extensions
  std::function<VkSurfaceKHR(VkInstance)> create_surface;  // set for a window: queue must present
  std::string device_filter;  // pick the first device whose name contains this (empty: best)
};

class VulkanContext {
 public:
  explicit VulkanContext(const ContextOptions& options);
  VulkanContext(const VulkanContext&) = delete;
  VulkanContext& operator=(const VulkanContext&) = delete;

  vk::raii::Context context;
  vk::raii::Instance instance{nullptr};
  vk::raii::DebugUtilsMessengerEXT messenger{nullptr};
  vk::raii::SurfaceKHR surface{nullptr};  // only with ContextOptions::create_surface
  vk::raii::PhysicalDevice physical{nullptr};
  vk::raii::Device device{nullptr};
  vk::raii::Queue queue{nullptr};
  std::uint32_t queue_family = 0;
  vk::raii::CommandPool command_pool{nullptr};

  vk::PhysicalDeviceProperties properties;
  bool block_compression = false;  // textureCompressionBC enabled (the device has it): BC light fields
  std::vector<std::string> enabled_layers;
  bool validation = false;

  // Warnings and errors reported through the debug messenger (validation, loader, driver).
  std::size_t message_count() const { return messages_.load(); }

  std::uint32_t memory_type(std::uint32_t type_bits, vk::MemoryPropertyFlags wanted) const;

  // Records commands into a fresh command buffer, submits them and waits for them to finish.
  void run_once(const std::function<void(const vk::raii::CommandBuffer&)>& record) const;

  // Largest sample count not above `wanted` that colour and depth attachments both support.
  vk::SampleCountFlagBits supported_samples(int wanted) const;

  // A depth format usable as a depth attachment.
  vk::Format depth_format() const;

 private:
  static VKAPI_ATTR VkBool32 VKAPI_CALL on_message(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                   VkDebugUtilsMessageTypeFlagsEXT types,
                                                   const VkDebugUtilsMessengerCallbackDataEXT* data, void* user);
  std::atomic<std::size_t> messages_{0};
};

}  // namespace render
