#pragma once
// The CPU quadrilinear lookup of a light-field slab: 16 samples, as four bilinear taps on the image
// planes of the four camera-plane layers around (s, t), blended bilinearly in (s, t).
//
// Written in float, in the order a GLSL fragment shader computes it, so the shader can mirror it
// line by line (axis_tap, then mix as GLSL defines it: a * (1 - w) + b * w):
//
//   ivec2 axis_tap(float x, int n) -> i0 = min(int(floor(clamp(x, 0, 1) * (n - 1))), n - 2),
//                                     w  = clamp(x, 0, 1) * (n - 1) - i0
//   vec4 bilinear(layer) = mix(mix(T(u0, v0), T(u0 + 1, v0), wu), mix(T(u0, v0 + 1), T(u0 + 1, v0 + 1), wu), wv)
//   layers l00 = t0 * Ns + s0, l10 = l00 + 1, l01 = l00 + Ns, l11 = l01 + 1
//   value = mix(mix(bilinear(l00), bilinear(l10), ws), mix(bilinear(l01), bilinear(l11), ws), wt)
//
// T(k, l) is texelFetch(layer, ivec2(k, l)). A shader that uses hardware bilinear filtering instead
// samples at ((u * (Nu - 1) + 0.5) / Nu, (v * (Nv - 1) + 0.5) / Nv) and differs by the device's
// sub-texel weight precision (subTexelPrecisionBits).
#include <glm/vec4.hpp>

#include "lightfield/container.hpp"
#include "lightfield/slab_geometry.hpp"

namespace lightfield {

// The two samples of one axis around parameter x (clamped to [0, 1]) on n >= 2 nodes: i0 and i0 + 1,
// with weight w on i0 + 1. NaN counts as 0.
struct AxisTap {
  int i0 = 0;
  float w = 0;
};
AxisTap axis_tap(float x, int n);

// The stored sample (s_i, t_j, u_k, v_l) of a slab.
glm::vec4 slab_texel(const LightField& field, int slab, int i, int j, int k, int l);

// Quadrilinear lookup in slab `slab` (an index into field.slabs) at (s, t, u, v); parameters are
// clamped to [0, 1].
glm::vec4 lookup_slab(const LightField& field, int slab, float s, float t, float u, float v);

// The largest R + G (acquisition bound plus interpolation estimate) over the 16 samples the lookup
// at (s, t, u, v) uses: the error estimate of that lookup.
float lookup_error(const LightField& field, int slab, float s, float t, float u, float v);

struct RayLookup {
  glm::vec4 value{0.0f};  // premultiplied RGBA; transparent where not covered
  float error = 0;        // lookup_error there; 0 where not covered
  int slab = -1;          // index into field.slabs, -1 if the ray's slab is not in the field
  SlabCoord coord;        // where the ray crosses that slab's planes
  bool covered = false;   // the ray crosses the slab's image window (and so may hit the box)
};

// What the light field shows along `ray`: pick the slab by the ray's direction
// (slab_for_direction), intersect its planes, and look up. Rays outside the image window miss the
// box and are transparent; (s, t) is clamped to the camera window.
RayLookup lookup_ray(const LightField& field, const Ray& ray);

// The depth-corrected lookup (the Lumigraph's, with the mesh as the proxy): what the light field
// shows at `point`, a point of the surface the slabs were cast against, seen from `eye`. The eye
// ray picks the slab and the four camera samples around (s, t), as in lookup_ray; then each camera
// sample looks along its own ray towards `point` (so the four see the same surface point, which
// removes the ghosting of the plain lookup), and of the 16 samples only those whose depth lies
// within depth_tolerance of the closest sample's distance from the point's depth count, their
// weights renormalised: samples that see another surface (in front of the point, behind its
// silhouette, or nothing) are left out, and where no sample sees the point itself (it is hidden
// from all four camera samples) the ones that come closest stand in. In float, in the order
// glsl/include/lightfield_lookup.glsl computes it.
RayLookup lookup_surface_point(const LightField& field, const glm::dvec3& eye, const glm::dvec3& point);

// How far a sample's depth (container.hpp: a fraction of the box along the slab's axis) may lie
// from the surface point's for the sample to count as seeing it: kDepthToleranceSpacings
// image-plane sample spacings (the larger of u and v), in those units.
inline constexpr double kDepthToleranceSpacings = 3.0;
float depth_tolerance(const Slab& slab, const SlabGrid& grid, const Box3& bounds);

}  // namespace lightfield
