// The GLSL light-field lookup (glsl/include/lightfield_lookup.glsl, the same code the display mode
// runs per fragment) applied to given (eye, surface point) pairs in a compute shader, headless: how
// the tests compare it with the CPU lookup (bake/lightfield/quadrilinear.hpp,
// lookup_surface_point). No Vulkan in this header. Test support (tests/render_hooks), not in the
// viewer.
#pragma once

#include "lightfield/container.hpp"

#include <glm/glm.hpp>

#include <string>
#include <vector>

namespace render {

struct LightFieldProbeResult {
  std::vector<glm::vec4> values;  // premultiplied RGBA per pair, as the shader computed it
  std::size_t validation_messages = 0;
  std::string device;
  std::uint32_t tiles_per_layer = 1;  // camera layers side by side in one array layer
};

struct LightFieldProbeOptions {
  bool validation = true;
  std::string device_filter;
  // Pretend the device allows at most this many array layers (0: its real limit), so that tests
  // can exercise the tiled layout with small light fields.
  std::uint32_t max_array_layers = 0;
};

// One lookup per pair: points[i] seen from eyes[i], in the light field's space.
LightFieldProbeResult probe_lightfield_lookups(const lightfield::LightFieldFile& file,
                                               const std::vector<glm::vec3>& eyes, const std::vector<glm::vec3>& points,
                                               const LightFieldProbeOptions& options = {});

}  // namespace render
