#pragma once
// The light field's resolution for `bake auto`: the image plane from what the scene's closest camera
// resolves, both planes within a memory budget.
//
// The image plane: one sample per pixel of the closest camera. The slab windows of the object's box
// (lightfield/slab_geometry.hpp) are at most W world units across; a pixel at the closest distance
// spans p (auto_resolution.hpp), so Nu = Nv = ceil(W / p) + 1 nodes give sample spacings of at most
// one pixel there (the surface lies within the box, near the image plane; the depth-corrected lookup
// reads the samples around where each camera sample's ray meets the surface).
// The budget: the viewer holds a light field's values and depths on the GPU, slabs x Ns Nt x Nu Nv
// samples of sample_bits (lightfield::gpu_bits_per_sample). When that exceeds the budget the camera plane is halved first,
// down to min_camera (the lookup's depth correction makes the camera plane the cheaper one to
// thin: measured on the demo teapot in bake/lightfield/README.md), then the image plane shrinks to
// fit.
#include <array>
#include <cstdint>
#include <string>

#include "auto/auto_resolution.hpp"
#include "scene/bake_object.hpp"

namespace bake {

struct LightFieldResolutionSettings {
  std::array<int, 2> camera{16, 16};  // the camera plane wanted
  std::array<int, 2> image{0, 0};     // the image plane wanted; 0: from the closest camera (else 64)
  int min_camera = 8;                 // the budget thins the camera plane down to this
  int slabs = 6;
  std::uint64_t sample_bits = 80;            // per sample on the GPU, values and depths (rgba16f + r16f)
  int image_multiple = 1;                    // image resolutions a multiple of this (4: block compression)
  std::uint64_t budget_bytes = 32ull << 20;  // values and depths on the GPU, per object
  int mesh_resolution = 16;                  // the proxy's tessellation (its box)
};

struct LightFieldResolution {
  std::array<int, 2> camera{16, 16}, image{64, 64};
  std::int64_t resolvable = 0;  // image-plane nodes the closest camera resolves (0: the cap does not apply)
  std::uint64_t gpu_bytes = 0;  // values and depths of the chosen resolutions
  bool budget_binds = false;
  std::string reason;  // one line: how the numbers came about
};

LightFieldResolution light_field_resolution(const BakeObject& object, const ResolutionCap& cap,
                                            const LightFieldResolutionSettings& settings);

}  // namespace bake
