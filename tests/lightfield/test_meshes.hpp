#pragma once
// Meshes for the light-field tests: a glTF file flattened to world space with tinygltf (a stand-in
// until the shading branch's mesh loader is merged), and generated shapes.
#include <filesystem>

#include "lightfield/triangle_mesh.hpp"

namespace lightfield::test {

// All triangle primitives of the default scene (or scene 0) in world space: node transforms
// applied (matrix or TRS), normals by the inverse transpose, u8/u16/u32 or no indices, sparse
// accessors applied. Throws std::runtime_error on anything it cannot read.
TriangleMesh load_gltf_mesh(const std::filesystem::path& path);

// A UV sphere: `segments` around (longitude), `rings` from pole to pole, with normals and
// texcoords (s = longitude / 2 pi, t = colatitude / pi), seam vertices duplicated.
TriangleMesh make_sphere(const glm::dvec3& center, double radius, int segments, int rings);

// A square in the plane z = `z`, [-half, half]^2 in x and y, two triangles, normal +z,
// texcoords (x, y) mapped to [0, 1]^2.
TriangleMesh make_square(double half, double z);

// A unit sphere at the origin and a sphere of radius 1/2 at (0.7, 0.6, 0.8), partly in front of it
// seen along every axis: a scene with occlusion edges.
TriangleMesh make_two_spheres();

}  // namespace lightfield::test
