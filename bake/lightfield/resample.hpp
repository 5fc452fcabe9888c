#pragma once
// Resampling a radiance source into regular two-plane slabs by casting every slab sample's ray
// through a BVH of the mesh.
//
// The source is abstract: a function of the surface hit (position, normal, texture coordinate,
// triangle) and the view direction that returns premultiplied RGBA and a bound on its error. The
// hierarchical AA acquisition over UV x view direction and brute-force shading are two such sources.
// For every sample the resampler stores the source's value rounded to the container's value format,
// R = the source's bound plus that rounding, and G = an estimate of the quadrilinear interpolation
// error around the sample (see container.hpp for the exact meaning). Rays that miss the mesh are
// transparent (RGBA 0) and exact (R = 0).
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <nlohmann/json.hpp>

#include "lightfield/bvh.hpp"
#include "lightfield/container.hpp"
#include "lightfield/slab_geometry.hpp"

namespace lightfield {

// Radiance leaving a surface point towards the eye: premultiplied linear RGBA, and a bound with
// |true - rgba| <= bound on every channel.
struct Radiance {
  glm::dvec4 rgba{0.0};
  double bound = 0;
};

// `incident` is the unit direction from the eye towards the hit point (RenderMan's I, normalised).
// Called from several threads at once; must be thread-safe.
using RadianceSource = std::function<Radiance(const SurfaceHit& hit, const glm::dvec3& incident)>;

struct ResampleOptions {
  SlabGrid grid{8, 8, 64, 64};
  double camera_distance = 0;  // <= 0: default_camera_distance of the padded box
  std::optional<Box3> bounds;  // box the slabs surround (then padded); default: the mesh's bounds
  ValueFormat value_format = ValueFormat::Rgba16f;
  std::vector<SlabId> slabs;  // which slabs to build, in this order; empty: all six
  bool estimate_interpolation = true;
  nlohmann::json source = nlohmann::json::object();  // description stored in the container
};

struct ResampleStats {
  std::uint64_t rays = 0;                // rays cast (samples and cell centres)
  std::uint64_t hits = 0;                // of which hit the mesh
  std::uint64_t source_evaluations = 0;  // calls of the radiance source
  double seconds = 0;
};

// Throws std::invalid_argument on bad options and std::runtime_error when the source returns a
// non-finite value or a negative or non-finite bound.
LightField resample_into_slabs(const Bvh& bvh, const RadianceSource& source, const ResampleOptions& options,
                               ResampleStats* stats = nullptr);

}  // namespace lightfield
