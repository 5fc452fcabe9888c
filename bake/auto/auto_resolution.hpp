#pragma once
// The finest texture a scene's closest camera can resolve on screen (`bake auto`).
//
// The orbit camera's eye stays between camera.distance[0] and [1] from camera.target. A surface
// point P at distance r from the target is then at least max(0, d0 - r, r - d1) from the eye, so
// the object is never closer than D = the minimum of that over the object (its tessellation, less
// the longest edge as a margin for curved surfaces). At distance D one pixel of a viewport H
// pixels high under a vertical field of view fov spans p = 2 D tan(fov / 2) / H world units. A
// texel spans |dP/ds| / W along s (|dP/dt| / H along t); texels smaller than a pixel at the
// closest distance are never seen, so W needs at most max |dP/ds| / p texels, rounded up to a power
// of two (the texel is then between half a pixel and one pixel wide). The speeds |dP/ds|, |dP/dt|
// come from the tessellation's triangles in world space (exact for meshes; chords of parametric
// surfaces, which the power-of-two rounding more than covers).
#include <cstdint>
#include <string>

#include "io/scene.hpp"
#include "scene/bake_object.hpp"

namespace bake {

struct ResolutionCap {
  bool applies = false;         // false: no distance/viewport in the scene, or the camera can reach the object
  std::string reason;           // one line
  double closest_distance = 0;  // lower bound of the eye-to-object distance
  double pixel_size = 0;        // world size of a pixel there
  double world_per_s = 0, world_per_t = 0;  // max |dP/ds|, |dP/dt| (world units per unit of s, t)
  std::int64_t width = 0, height = 0;       // the resolution the closest camera can resolve
};

ResolutionCap resolution_cap(const BakeObject& object, const io::Camera& camera, int tessellation = 32);

// The next power of two >= x (x >= 1), at most 2^30.
std::int64_t next_power_of_two(double x);

}  // namespace bake
