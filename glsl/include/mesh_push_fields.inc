// The push constants of every mesh pipeline, defined once for GLSL (glsl/include/mesh_push.glsl)
// and C++ (render/mesh_push.hpp): each includes this list with MESH_PUSH_FIELD(type, name)
// defined, so the two cannot fall out of step. 128 bytes, the guaranteed minimum; the types are
// GLSL's, and glm's of the same names in C++ (16-byte aligned, so std430 and C++ agree, which
// tests/render/shader_interface_test.cpp checks against the compiled SPIR-V).
MESH_PUSH_FIELD(mat4, clip_from_object)  // projection * view * node world matrix
MESH_PUSH_FIELD(vec4, base_color)        // glTF baseColorFactor (gltf mode)
// x: alpha at or above which a fragment is opaque (drawn in the opaque pass)
// y: alpha below which a fragment is a hole (dropped)
// z: 1 = use the material's alpha, 0 = treat it as 1 (glTF OPAQUE)
MESH_PUSH_FIELD(vec4, alpha)
// x: 1 = show the error map as a heat map; y, z: log2 of the errors at the bottom and top of
// its scale
MESH_PUSH_FIELD(vec4, overlay)
// x: framebuffer width; y: fragments kept per pixel (translucent pass); z: instance index (svbrdf)
MESH_PUSH_FIELD(uvec4, target)
