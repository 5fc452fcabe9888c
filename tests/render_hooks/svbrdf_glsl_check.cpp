#include "svbrdf_glsl_check.hpp"

#include "glsl/spirv.hpp"
#include "render/gpu_resources.hpp"
#include "render/vulkan_context.hpp"

#include <array>
#include <cstring>
#include <span>
#include <stdexcept>

namespace render {

WardGlslResult run_ward_glsl(const std::vector<float>& cases, bool validation) {
  if (cases.empty() || cases.size() % 12) throw std::invalid_argument("run_ward_glsl: 12 floats per case");
  const std::uint32_t count = std::uint32_t(cases.size() / 12);
  ContextOptions co;
  co.validation = validation;
  WardGlslResult result;
  {
    VulkanContext ctx(co);
    result.device = ctx.properties.deviceName.data();
    const vk::DeviceSize in_bytes = cases.size() * sizeof(float), out_bytes = 2ull * count * sizeof(float);
    Buffer in = create_buffer(ctx, in_bytes, vk::BufferUsageFlagBits::eStorageBuffer, true);
    Buffer out = create_buffer(ctx, out_bytes, vk::BufferUsageFlagBits::eStorageBuffer, true);
    std::memcpy(in.mapped, cases.data(), in_bytes);

    const auto stage = vk::ShaderStageFlagBits::eCompute;
    const auto storage = vk::DescriptorType::eStorageBuffer;
    const std::array<vk::DescriptorSetLayoutBinding, 2> bindings = {
        vk::DescriptorSetLayoutBinding{
            .binding = 0, .descriptorType = storage, .descriptorCount = 1, .stageFlags = stage},
        vk::DescriptorSetLayoutBinding{
            .binding = 1, .descriptorType = storage, .descriptorCount = 1, .stageFlags = stage}};
    const vk::raii::DescriptorSetLayout set_layout(
        ctx.device, vk::DescriptorSetLayoutCreateInfo{.bindingCount = std::uint32_t(bindings.size()),
                                                      .pBindings = bindings.data()});
    const vk::PushConstantRange push{.stageFlags = stage, .offset = 0, .size = sizeof(std::uint32_t)};
    const vk::DescriptorSetLayout raw_layout = *set_layout;
    const vk::raii::PipelineLayout layout(ctx.device, vk::PipelineLayoutCreateInfo{.setLayoutCount = 1,
                                                                                   .pSetLayouts = &raw_layout,
                                                                                   .pushConstantRangeCount = 1,
                                                                                   .pPushConstantRanges = &push});
    const std::span<const std::uint32_t> words = glsl::check_spirv("svbrdf_ward_test.comp");
    const vk::raii::ShaderModule module(
        ctx.device,
        vk::ShaderModuleCreateInfo{.codeSize = words.size() * sizeof(std::uint32_t), .pCode = words.data()});
    const vk::raii::Pipeline pipeline(
        ctx.device, nullptr,
        vk::ComputePipelineCreateInfo{.stage = {.stage = stage, .module = *module, .pName = "main"},
                                      .layout = *layout});
    const vk::DescriptorPoolSize size{.type = storage, .descriptorCount = 2};
    const vk::raii::DescriptorPool pool(
        ctx.device, vk::DescriptorPoolCreateInfo{.flags = vk::DescriptorPoolCreateFlagBits::eFreeDescriptorSet,
                                                 .maxSets = 1,
                                                 .poolSizeCount = 1,
                                                 .pPoolSizes = &size});
    vk::raii::DescriptorSets sets(
        ctx.device,
        vk::DescriptorSetAllocateInfo{.descriptorPool = *pool, .descriptorSetCount = 1, .pSetLayouts = &raw_layout});
    const vk::DescriptorBufferInfo in_info{.buffer = *in.buffer, .offset = 0, .range = in_bytes};
    const vk::DescriptorBufferInfo out_info{.buffer = *out.buffer, .offset = 0, .range = out_bytes};
    const std::array<vk::WriteDescriptorSet, 2> writes = {vk::WriteDescriptorSet{.dstSet = *sets.front(),
                                                                                 .dstBinding = 0,
                                                                                 .descriptorCount = 1,
                                                                                 .descriptorType = storage,
                                                                                 .pBufferInfo = &in_info},
                                                          vk::WriteDescriptorSet{.dstSet = *sets.front(),
                                                                                 .dstBinding = 1,
                                                                                 .descriptorCount = 1,
                                                                                 .descriptorType = storage,
                                                                                 .pBufferInfo = &out_info}};
    ctx.device.updateDescriptorSets(writes, {});
    ctx.run_once([&](const vk::raii::CommandBuffer& cmd) {
      cmd.bindPipeline(vk::PipelineBindPoint::eCompute, *pipeline);
      cmd.bindDescriptorSets(vk::PipelineBindPoint::eCompute, *layout, 0, *sets.front(), {});
      cmd.pushConstants<std::uint32_t>(*layout, stage, 0, count);
      cmd.dispatch((count + 63) / 64, 1, 1);
      memory_barrier(cmd, vk::PipelineStageFlagBits2::eComputeShader, vk::AccessFlagBits2::eShaderStorageWrite,
                     vk::PipelineStageFlagBits2::eHost, vk::AccessFlagBits2::eHostRead);
    });
    result.terms.resize(2ull * count);
    std::memcpy(result.terms.data(), out.mapped, out_bytes);
    result.validation_messages = ctx.message_count();
  }
  return result;
}

}  // namespace render
