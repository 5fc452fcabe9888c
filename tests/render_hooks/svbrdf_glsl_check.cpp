#include "svbrdf_glsl_check.hpp"

#include "compute_check.hpp"

#include "render/gpu_resources.hpp"
#include "render/vulkan_context.hpp"

#include <array>
#include <cstring>
#include <span>
#include <stdexcept>

namespace render {

LobeGlslResult run_lobe_glsl(const std::vector<float>& cases, bool validation, bool renderman) {
  if (cases.empty() || cases.size() % 12) throw std::invalid_argument("run_lobe_glsl: 12 floats per case");
  const std::uint32_t count = std::uint32_t(cases.size() / 12);
  ContextOptions co;
  co.validation = validation;
  LobeGlslResult result;
  {
    VulkanContext ctx(co);
    result.device = ctx.properties.deviceName.data();
    const vk::DeviceSize in_bytes = cases.size() * sizeof(float), out_bytes = 2ull * count * sizeof(float);
    Buffer in = create_buffer(ctx, in_bytes, vk::BufferUsageFlagBits::eStorageBuffer, true);
    Buffer out = create_buffer(ctx, out_bytes, vk::BufferUsageFlagBits::eStorageBuffer, true);
    std::memcpy(in.mapped, cases.data(), in_bytes);

    constexpr auto kStorage = vk::DescriptorType::eStorageBuffer;
    constexpr vk::ShaderStageFlags kCompute = vk::ShaderStageFlagBits::eCompute;
    static constexpr std::array<DescriptorBinding, 2> kBindings = {{{kStorage, kCompute}, {kStorage, kCompute}}};
    const ComputeCheck check(ctx, renderman ? "svbrdf_renderman_test.comp" : "svbrdf_ward_test.comp", kBindings);
    check.writer().buffer(*in.buffer, in_bytes).buffer(*out.buffer, out_bytes).update(ctx);
    check.run(ctx, count);
    result.terms.resize(2ull * count);
    std::memcpy(result.terms.data(), out.mapped, out_bytes);
    result.validation_messages = ctx.message_count();
  }
  return result;
}

}  // namespace render
