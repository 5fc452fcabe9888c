#include "compute_check.hpp"

#include "glsl/spirv.hpp"
#include "render/gpu_resources.hpp"

#include <span>

namespace render {

namespace {

constexpr vk::ShaderStageFlags kStage = vk::ShaderStageFlagBits::eCompute;
constexpr std::uint32_t kGroupSize = 64;  // local_size_x of the check shaders

vk::raii::PipelineLayout create_layout(const VulkanContext& ctx, const vk::raii::DescriptorSetLayout& set_layout) {
  const vk::PushConstantRange push{.stageFlags = kStage, .offset = 0, .size = sizeof(std::uint32_t)};
  const vk::DescriptorSetLayout raw = *set_layout;
  return vk::raii::PipelineLayout(
      ctx.device,
      vk::PipelineLayoutCreateInfo{
          .setLayoutCount = 1, .pSetLayouts = &raw, .pushConstantRangeCount = 1, .pPushConstantRanges = &push});
}

vk::raii::Pipeline create_pipeline(const VulkanContext& ctx, std::string_view shader,
                                   const vk::raii::PipelineLayout& layout) {
  const std::span<const std::uint32_t> words = glsl::check_spirv(shader);
  const vk::raii::ShaderModule module(
      ctx.device, vk::ShaderModuleCreateInfo{.codeSize = words.size() * sizeof(std::uint32_t), .pCode = words.data()});
  return vk::raii::Pipeline(
      ctx.device, nullptr,
      vk::ComputePipelineCreateInfo{
          .stage = {.stage = vk::ShaderStageFlagBits::eCompute, .module = *module, .pName = "main"},
          .layout = *layout});
}

}  // namespace

ComputeCheck::ComputeCheck(const VulkanContext& ctx, std::string_view shader, SetBindings bindings)
    : bindings_(bindings),
      set_layout_(create_set_layout(ctx, bindings)),
      layout_(create_layout(ctx, set_layout_)),
      pipeline_(create_pipeline(ctx, shader, layout_)),
      pool_(create_descriptor_pool(ctx, {bindings})),
      set_(allocate_set(ctx, pool_, set_layout_)) {}

void ComputeCheck::run(const VulkanContext& ctx, std::uint32_t count) const {
  ctx.run_once([&](const vk::raii::CommandBuffer& cmd) {
    cmd.bindPipeline(vk::PipelineBindPoint::eCompute, *pipeline_);
    cmd.bindDescriptorSets(vk::PipelineBindPoint::eCompute, *layout_, 0, *set_, {});
    cmd.pushConstants<std::uint32_t>(*layout_, kStage, 0, count);
    cmd.dispatch((count + kGroupSize - 1) / kGroupSize, 1, 1);
    memory_barrier(cmd, vk::PipelineStageFlagBits2::eComputeShader, vk::AccessFlagBits2::eShaderStorageWrite,
                   vk::PipelineStageFlagBits2::eHost, vk::AccessFlagBits2::eHostRead);
  });
}

}  // namespace render
