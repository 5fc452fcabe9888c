#include "lightfield_probe.hpp"

#include "compute_check.hpp"

#include "render/lightfield_gpu.hpp"

#include <algorithm>
#include <array>
#include <cstring>
#include <span>
#include <stdexcept>

namespace render {

LightFieldProbeResult probe_lightfield_lookups(const lightfield::LightFieldFile& file,
                                               const std::vector<glm::vec3>& eyes, const std::vector<glm::vec3>& points,
                                               const LightFieldProbeOptions& options) {
  if (eyes.size() != points.size()) throw std::invalid_argument("probe_lightfield_lookups: one point per eye");
  LightFieldProbeResult result;
  ContextOptions co;
  co.validation = options.validation;
  co.device_filter = options.device_filter;
  VulkanContext ctx(co);
  result.device = ctx.properties.deviceName.data();
  {
    const LightFieldGpu gpu = upload_lightfield(ctx, file, options.max_array_layers);
    result.tiles_per_layer = gpu.tiles_x * gpu.tiles_y;
    const std::size_t n = eyes.size();
    Buffer pairs = create_buffer(ctx, std::max<std::size_t>(1, 2 * n) * sizeof(glm::vec4),
                                 vk::BufferUsageFlagBits::eStorageBuffer, true);
    Buffer out = create_buffer(ctx, std::max<std::size_t>(1, n) * sizeof(glm::vec4),
                               vk::BufferUsageFlagBits::eStorageBuffer, true);
    auto* p = static_cast<glm::vec4*>(pairs.mapped);
    for (std::size_t i = 0; i < n; ++i) {
      p[2 * i] = glm::vec4(eyes[i], 1.0f);
      p[2 * i + 1] = glm::vec4(points[i], 1.0f);
    }
    constexpr auto kSampled = vk::DescriptorType::eCombinedImageSampler;
    constexpr auto kStorage = vk::DescriptorType::eStorageBuffer;
    constexpr vk::ShaderStageFlags kCompute = vk::ShaderStageFlagBits::eCompute;
    constexpr auto kUniform = vk::DescriptorType::eUniformBuffer;
    static constexpr std::array<DescriptorBinding, 5> kBindings = {
        {{kSampled, kCompute}, {kUniform, kCompute}, {kSampled, kCompute}, {kStorage, kCompute}, {kStorage, kCompute}}};
    const ComputeCheck check(ctx, "lightfield_probe.comp", kBindings);
    check.writer()
        .image(*gpu.values_sampler, *gpu.values.view)
        .buffer(*gpu.table.buffer)
        .image(*gpu.values_sampler, *gpu.depths.view)
        .buffer(*pairs.buffer)
        .buffer(*out.buffer)
        .update(ctx);
    check.run(ctx, std::uint32_t(n));
    result.values.resize(n);
    std::memcpy(result.values.data(), out.mapped, n * sizeof(glm::vec4));
  }
  ctx.device.waitIdle();
  result.validation_messages = ctx.message_count();
  return result;
}

}  // namespace render
