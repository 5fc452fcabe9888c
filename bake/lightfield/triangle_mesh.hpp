#pragma once
// The light field casts rays against the surfaces' own mesh type (surface::TriangleMesh); these
// are the glm views of it that the ray caster's arithmetic uses.
#include <array>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "lightfield/slab_geometry.hpp"
#include "surface/triangle_mesh.hpp"

namespace lightfield {

using surface::TriangleMesh;

inline glm::dvec3 to_glm(const shading::Vec3<double>& v) { return {v.x, v.y, v.z}; }
inline glm::dvec2 to_glm(const std::array<double, 2>& v) { return {v[0], v[1]}; }
inline shading::Vec3<double> from_glm(const glm::dvec3& v) { return {v.x, v.y, v.z}; }

// The bounding box of the vertices that triangles use.
Box3 bounds(const TriangleMesh& mesh);

}  // namespace lightfield
