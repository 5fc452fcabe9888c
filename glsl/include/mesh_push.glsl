// Push constants shared by every mesh pipeline (128 bytes, the guaranteed minimum). The C++
// mirror is render::MeshPush in render/pipelines.hpp; keep the two in step.
layout(push_constant) uniform MeshPush {
  mat4 clip_from_object;  // projection * view * node world matrix
  vec4 base_color;        // glTF baseColorFactor (gltf mode)
  // x: alpha at or above which a fragment is opaque (drawn in the opaque pass)
  // y: alpha below which a fragment is a hole (dropped)
  // z: 1 = use the material's alpha, 0 = treat it as 1 (glTF OPAQUE)
  vec4 alpha;
  // x: 1 = show the error map as a heat map; y, z: log2 of the errors at the bottom and top of
  // its scale
  vec4 overlay;
  // x: framebuffer width; y: fragments kept per pixel (translucent pass)
  uvec4 target;
} pc;
