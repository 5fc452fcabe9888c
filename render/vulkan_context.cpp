#include "render/vulkan_context.hpp"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <stdexcept>

// Sanitizer builds keep the Vulkan drivers mapped (see keep_drivers_mapped below).
#if defined(__SANITIZE_ADDRESS__)
#define SHADEBAKE_KEEP_DRIVERS_MAPPED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define SHADEBAKE_KEEP_DRIVERS_MAPPED 1
#endif
#endif
#if SHADEBAKE_KEEP_DRIVERS_MAPPED
#include <dlfcn.h>
#include <link.h>
#endif

namespace render {
namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

bool has_layer(const vk::raii::Context& context, const char* name) {
  for (const auto& l : context.enumerateInstanceLayerProperties())
    if (std::strcmp(l.layerName, name) == 0) return true;
  return false;
}

bool has_instance_extension(const vk::raii::Context& context, const char* name) {
  for (const auto& e : context.enumerateInstanceExtensionProperties())
    if (std::strcmp(e.extensionName, name) == 0) return true;
  return false;
}

// Discrete GPUs first, lavapipe (a CPU device) last.
int device_rank(vk::PhysicalDeviceType type) {
  switch (type) {
    case vk::PhysicalDeviceType::eDiscreteGpu:
      return 4;
    case vk::PhysicalDeviceType::eIntegratedGpu:
      return 3;
    case vk::PhysicalDeviceType::eVirtualGpu:
      return 2;
    case vk::PhysicalDeviceType::eCpu:
      return 1;
    default:
      return 0;
  }
}

#if SHADEBAKE_KEEP_DRIVERS_MAPPED
// The loader dlclose()s the drivers when the instance is destroyed, so LeakSanitizer's check at
// exit cannot tell which library a leak inside a driver came from ("unknown module") and its
// suppressions (tests/sanitizers/lsan.supp name the driver's library) cannot match. In sanitizer
// builds only, every loaded Vulkan driver (a library that defines vk_icdGetInstanceProcAddr
// itself) is marked RTLD_NODELETE while the instance holds it; nothing else is pinned.
void keep_drivers_mapped() {
  std::vector<std::string> loaded;
  dl_iterate_phdr(
      [](dl_phdr_info* info, std::size_t, void* out) {
        if (info->dlpi_name && info->dlpi_name[0])
          static_cast<std::vector<std::string>*>(out)->push_back(info->dlpi_name);
        return 0;
      },
      &loaded);
  for (const std::string& name : loaded) {
    void* handle = dlopen(name.c_str(), RTLD_NOW | RTLD_NOLOAD);
    if (!handle) continue;
    Dl_info where{};
    void* entry = dlsym(handle, "vk_icdGetInstanceProcAddr");
    const bool is_driver = entry && dladdr(entry, &where) && where.dli_fname && name == where.dli_fname;
    if (is_driver) dlopen(name.c_str(), RTLD_NOW | RTLD_NOLOAD | RTLD_NODELETE);  // never closed: pinned
    dlclose(handle);
  }
}
#endif

}  // namespace

VKAPI_ATTR VkBool32 VKAPI_CALL VulkanContext::on_message(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                         VkDebugUtilsMessageTypeFlagsEXT,
                                                         const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
  auto* self = static_cast<VulkanContext*>(user);
  self->messages_.fetch_add(1);
  const char* level = (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) ? "error" : "warning";
  std::fprintf(stderr, "vulkan %s: %s\n", level, data && data->pMessage ? data->pMessage : "(no text)");
  return VK_FALSE;
}

VulkanContext::VulkanContext(const ContextOptions& options) {
  const std::uint32_t loader_version = context.enumerateInstanceVersion();
  if (loader_version < VK_API_VERSION_1_3)
    throw std::runtime_error("the Vulkan loader supports only version " +
                             std::to_string(VK_API_VERSION_MAJOR(loader_version)) + "." +
                             std::to_string(VK_API_VERSION_MINOR(loader_version)) + "; 1.3 is needed");

  std::vector<const char*> layers;
  std::vector<const char*> extensions;
  for (const std::string& e : options.instance_extensions) extensions.push_back(e.c_str());
  validation = options.validation;
  if (validation) {
    if (!has_layer(context, kValidationLayer))
      throw std::runtime_error(std::string("validation requested but ") + kValidationLayer +
                               " is not installed (Debian: vulkan-validationlayers)");
    if (!has_instance_extension(context, VK_EXT_DEBUG_UTILS_EXTENSION_NAME))
      throw std::runtime_error("validation requested but VK_EXT_debug_utils is missing");
    layers.push_back(kValidationLayer);
    extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    enabled_layers.emplace_back(kValidationLayer);
  }

  const vk::DebugUtilsMessengerCreateInfoEXT messenger_info{
      .messageSeverity =
          vk::DebugUtilsMessageSeverityFlagBitsEXT::eWarning | vk::DebugUtilsMessageSeverityFlagBitsEXT::eError,
      .messageType = vk::DebugUtilsMessageTypeFlagBitsEXT::eGeneral |
                     vk::DebugUtilsMessageTypeFlagBitsEXT::eValidation |
                     vk::DebugUtilsMessageTypeFlagBitsEXT::ePerformance,
      .pfnUserCallback = &VulkanContext::on_message,
      .pUserData = this};

  const vk::ApplicationInfo app{.pApplicationName = "shadebake viewer",
                                .applicationVersion = 1,
                                .pEngineName = "shadebake",
                                .engineVersion = 1,
                                .apiVersion = VK_API_VERSION_1_3};
  const vk::InstanceCreateInfo instance_info{
      // Chained at creation too, so that messages from instance creation itself are counted.
      .pNext = validation ? &messenger_info : nullptr,           .pApplicationInfo = &app,
      .enabledLayerCount = std::uint32_t(layers.size()),         .ppEnabledLayerNames = layers.data(),
      .enabledExtensionCount = std::uint32_t(extensions.size()), .ppEnabledExtensionNames = extensions.data()};
  instance = vk::raii::Instance(context, instance_info);
#if SHADEBAKE_KEEP_DRIVERS_MAPPED
  keep_drivers_mapped();
#endif
  if (validation) messenger = vk::raii::DebugUtilsMessengerEXT(instance, messenger_info);

  if (options.create_surface) {
    VkSurfaceKHR raw = options.create_surface(static_cast<VkInstance>(*instance));
    if (raw == VK_NULL_HANDLE) throw std::runtime_error("cannot create a Vulkan surface for the window");
    surface = vk::raii::SurfaceKHR(instance, raw);
  }

  // Choose the device: Vulkan 1.3, a graphics queue (that can present, for a window), the
  // features the renderer uses; among those the best ranked type.
  vk::raii::PhysicalDevices devices(instance);
  int best_rank = -1;
  std::string rejected;
  for (auto& d : devices) {
    const vk::PhysicalDeviceProperties p = d.getProperties();
    const std::string name = p.deviceName.data();
    if (!options.device_filter.empty() && name.find(options.device_filter) == std::string::npos) continue;
    auto reject = [&](const std::string& why) { rejected += " " + name + ": " + why + ";"; };
    if (p.apiVersion < VK_API_VERSION_1_3) {
      reject("not Vulkan 1.3");
      continue;
    }
    const auto chain = d.getFeatures2<vk::PhysicalDeviceFeatures2, vk::PhysicalDeviceVulkan13Features>();
    const auto& f10 = chain.get<vk::PhysicalDeviceFeatures2>().features;
    const auto& f13 = chain.get<vk::PhysicalDeviceVulkan13Features>();
    if (!f13.dynamicRendering || !f13.synchronization2 || !f10.fragmentStoresAndAtomics) {
      reject("lacks dynamic rendering, synchronization2 or fragment stores");
      continue;
    }
    std::optional<std::uint32_t> family;
    const auto families = d.getQueueFamilyProperties();
    for (std::uint32_t i = 0; i < families.size() && !family; ++i) {
      if (!(families[i].queueFlags & vk::QueueFlagBits::eGraphics)) continue;
      if (*surface && !d.getSurfaceSupportKHR(i, *surface)) continue;
      family = i;
    }
    if (!family) {
      reject(*surface ? "no graphics queue that can present to the window" : "no graphics queue");
      continue;
    }
    const int rank = device_rank(p.deviceType);
    if (rank > best_rank) {
      best_rank = rank;
      physical = d;
      queue_family = *family;
      properties = p;
      block_compression = f10.textureCompressionBC == VK_TRUE;
    }
  }
  if (best_rank < 0)
    throw std::runtime_error(
        "no usable Vulkan 1.3 device" +
        (options.device_filter.empty() ? std::string() : " matching '" + options.device_filter + "'") +
        (rejected.empty() ? std::string() : " (" + rejected.substr(1) + ")"));

  const float priority = 1.0f;
  const vk::DeviceQueueCreateInfo queue_info{
      .queueFamilyIndex = queue_family, .queueCount = 1, .pQueuePriorities = &priority};
  std::vector<const char*> device_extensions;
  if (*surface) device_extensions.push_back(VK_KHR_SWAPCHAIN_EXTENSION_NAME);
  vk::PhysicalDeviceVulkan13Features features13{
      .synchronization2 = VK_TRUE,
      .dynamicRendering = VK_TRUE,
      // Mandatory in Vulkan 1.3; glslang's SPIR-V 1.6 compute shaders (svbrdf_ward_test.comp)
      // declare their workgroup size with LocalSizeId, which needs it enabled.
      .maintenance4 = VK_TRUE};
  const vk::PhysicalDeviceFeatures2 features{
      .pNext = &features13,
      .features = {.textureCompressionBC = block_compression ? VK_TRUE : VK_FALSE,
                   .fragmentStoresAndAtomics = VK_TRUE}};
  const vk::DeviceCreateInfo device_info{.pNext = &features,
                                         .queueCreateInfoCount = 1,
                                         .pQueueCreateInfos = &queue_info,
                                         .enabledExtensionCount = std::uint32_t(device_extensions.size()),
                                         .ppEnabledExtensionNames = device_extensions.data()};
  device = vk::raii::Device(physical, device_info);
  queue = vk::raii::Queue(device, queue_family, 0);
  command_pool = vk::raii::CommandPool(
      device, vk::CommandPoolCreateInfo{.flags = vk::CommandPoolCreateFlagBits::eResetCommandBuffer,
                                        .queueFamilyIndex = queue_family});
}

std::uint32_t VulkanContext::memory_type(std::uint32_t type_bits, vk::MemoryPropertyFlags wanted) const {
  const vk::PhysicalDeviceMemoryProperties mem = physical.getMemoryProperties();
  for (std::uint32_t i = 0; i < mem.memoryTypeCount; ++i)
    if ((type_bits & (1u << i)) && (mem.memoryTypes[i].propertyFlags & wanted) == wanted) return i;
  throw std::runtime_error("no Vulkan memory type with the required properties");
}

void VulkanContext::run_once(const std::function<void(const vk::raii::CommandBuffer&)>& record) const {
  vk::raii::CommandBuffers buffers(
      device, vk::CommandBufferAllocateInfo{
                  .commandPool = *command_pool, .level = vk::CommandBufferLevel::ePrimary, .commandBufferCount = 1});
  const vk::raii::CommandBuffer& cmd = buffers.front();
  cmd.begin(vk::CommandBufferBeginInfo{.flags = vk::CommandBufferUsageFlagBits::eOneTimeSubmit});
  record(cmd);
  cmd.end();
  vk::raii::Fence fence(device, vk::FenceCreateInfo{});
  const vk::CommandBuffer raw = *cmd;
  queue.submit(vk::SubmitInfo{.commandBufferCount = 1, .pCommandBuffers = &raw}, *fence);
  if (device.waitForFences(*fence, VK_TRUE, UINT64_MAX) != vk::Result::eSuccess)
    throw std::runtime_error("waiting for an upload to finish failed");
}

vk::SampleCountFlagBits VulkanContext::supported_samples(int wanted) const {
  const vk::SampleCountFlags counts =
      properties.limits.framebufferColorSampleCounts & properties.limits.framebufferDepthSampleCounts;
  for (int s : {64, 32, 16, 8, 4, 2}) {
    if (s > wanted) continue;
    const auto bit = static_cast<vk::SampleCountFlagBits>(s);
    if (counts & bit) return bit;
  }
  return vk::SampleCountFlagBits::e1;
}

vk::Format VulkanContext::depth_format() const {
  for (vk::Format f : {vk::Format::eD32Sfloat, vk::Format::eD32SfloatS8Uint, vk::Format::eD24UnormS8Uint})
    if (physical.getFormatProperties(f).optimalTilingFeatures & vk::FormatFeatureFlagBits::eDepthStencilAttachment)
      return f;
  throw std::runtime_error("the device supports no depth attachment format");
}

}  // namespace render
