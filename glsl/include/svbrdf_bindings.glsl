// Set 1 of display mode "svbrdf" (its bindings listed in render/svbrdf_mode.cpp, its uniform blocks
// in render/svbrdf_uniforms.hpp): the object's parameter maps, its fit-error map, the frame's lights
// and the object's instance transforms.
layout(set = 1, binding = 0) uniform sampler2D diffuse_map;   // rho_d, A = coverage
layout(set = 1, binding = 1) uniform sampler2D specular_map;  // rho_s
layout(set = 1, binding = 2) uniform sampler2D lobe_map;      // a_t, a_b, psi
layout(set = 1, binding = 3) uniform sampler2D normal_map;    // lobe normal in (T0, B0, N0)
layout(set = 1, binding = 4) uniform sampler2D ambient_map;   // Ci under ambient light 1, A = Oi
layout(set = 1, binding = 5) uniform sampler2D error_map;     // fit error (relative RMS)

// Both sizes come from glsl/CMakeLists.txt (glsl::kSvbrdfMaxLights and kSvbrdfMaxInstances in C++).
#if !defined(SVBRDF_MAX_LIGHTS) || !defined(SVBRDF_MAX_INSTANCES)
#error "compile with -DSVBRDF_MAX_LIGHTS and -DSVBRDF_MAX_INSTANCES (glsl/CMakeLists.txt)"
#endif
const int kSvbrdfMaxLights = SVBRDF_MAX_LIGHTS;
const int kSvbrdfMaxInstances = SVBRDF_MAX_INSTANCES;

layout(std140, set = 1, binding = 6) uniform SvbrdfFrame {
  vec4 eye;      // xyz: camera position (world)
  vec4 ambient;  // rgb: sum of the ambient lights' colour x intensity
  uvec4 count;   // x: lights in use
  vec4 light_vector[kSvbrdfMaxLights];  // xyz: towards the light (distant, unit) or its position
                                        // (point); w: 0 distant, 1 point
  vec4 light_color[kSvbrdfMaxLights];   // rgb: colour x intensity
} frame;

layout(std140, set = 1, binding = 7) uniform SvbrdfInstances {
  mat4 world[kSvbrdfMaxInstances];   // world from object
  mat4 normal[kSvbrdfMaxInstances];  // its inverse transpose (upper 3x3)
} instances;
