// What the C++ and the GLSL share is defined once (glsl/include/mesh_push_fields.inc, the sizes in
// glsl/CMakeLists.txt); these tests read the compiled SPIR-V back and fail when the two disagree:
// MeshPush in every shader that declares it, and the svbrdf mode's uniform blocks.
#include "spirv_blocks.hpp"

#include "glsl/shared_constants.hpp"
#include "glsl/spirv.hpp"
#include "render/mesh_push.hpp"
#include "render/svbrdf_uniforms.hpp"

#include <gtest/gtest.h>

#include <cstddef>

namespace {

using reftest::SpirvMember;

void expect_members(const std::vector<SpirvMember>& glsl, const std::vector<SpirvMember>& cpp,
                    const std::string& where) {
  ASSERT_EQ(glsl.size(), cpp.size()) << where;
  for (std::size_t i = 0; i < cpp.size(); ++i) {
    EXPECT_EQ(glsl[i].name, cpp[i].name) << where << " member " << i;
    EXPECT_EQ(glsl[i].offset, cpp[i].offset) << where << " " << cpp[i].name;
    EXPECT_EQ(glsl[i].array_length, cpp[i].array_length) << where << " " << cpp[i].name;
  }
}

TEST(ShaderInterface, MeshPushMatchesEveryShaderThatDeclaresIt) {
  const std::vector<SpirvMember> cpp = {
#define MESH_PUSH_FIELD(type, name) {#name, std::uint32_t(offsetof(render::MeshPush, name)), 0},
#include "glsl/include/mesh_push_fields.inc"
#undef MESH_PUSH_FIELD
  };
  for (const char* variant :
       {"mesh.vert", "texture_opaque.frag", "texture_translucent.frag", "texture_solid.frag",
        "texture_overlay_opaque.frag", "texture_overlay_solid.frag", "texture_overlay_translucent.frag",
        "gltf_opaque.frag", "gltf_translucent.frag", "lightfield.vert", "lightfield_opaque.frag",
        "lightfield_overlay_opaque.frag", "svbrdf.vert", "svbrdf_opaque.frag", "svbrdf_translucent.frag"}) {
    const std::vector<SpirvMember> glsl = reftest::spirv_block_members(glsl::spirv(variant), "MeshPush");
    if (glsl.empty()) continue;  // a stage that never reads the push constants
    expect_members(glsl, cpp, variant);
  }
  // At least the mesh vertex shader declares the block, so the comparison above is not vacuous.
  EXPECT_FALSE(reftest::spirv_block_members(glsl::spirv("mesh.vert"), "MeshPush").empty());
}

TEST(ShaderInterface, SvbrdfUniformBlocksMatchTheirCppMirrors) {
  using F = render::SvbrdfFrameUniforms;
  using I = render::SvbrdfInstanceUniforms;
  const auto lights = std::uint32_t(glsl::kSvbrdfMaxLights), instances = std::uint32_t(glsl::kSvbrdfMaxInstances);
  const std::vector<SpirvMember> frame = {{"eye", offsetof(F, eye), 0},
                                          {"ambient", offsetof(F, ambient), 0},
                                          {"count", offsetof(F, count), 0},
                                          {"light_vector", offsetof(F, light_vector), lights},
                                          {"light_color", offsetof(F, light_color), lights}};
  const std::vector<SpirvMember> inst = {{"world", offsetof(I, world), instances},
                                         {"normal", offsetof(I, normal), instances}};
  for (const char* variant : {"svbrdf_opaque.frag", "svbrdf_translucent.frag"})
    expect_members(reftest::spirv_block_members(glsl::spirv(variant), "SvbrdfFrame"), frame, variant);
  expect_members(reftest::spirv_block_members(glsl::spirv("svbrdf.vert"), "SvbrdfInstances"), inst, "svbrdf.vert");
}

}  // namespace
