#pragma once
// The view-direction parameterisation of the light-field acquisition: six cube faces, matching
// the six slabs.
//
// A view direction v (unit, from the surface towards the eye) belongs to the face of its largest
// component: face (axis k, sign sigma) holds the directions with |v_k| >= |v_i|, |v_j| and
// sign(v_k) = sigma, where i = (k + 1) % 3 and j = (k + 2) % 3. Inside a face, v is given by two
// parameters (a, b) in [-1, 1]^2, the gnomonic (central) projection onto the cube face:
//
//   v(a, b) = (sigma e_k + a e_i + b e_j) / sqrt(1 + a^2 + b^2)      a = v_i / |v_k|, b = v_j / |v_k|
//
// Why this one:
//  - A ray of slab (k, sigma) travels along d = -v with |d_k| largest and d_k on the other side
//    (slab_for_direction): the face of a view direction is the slab of its ray, so each slab
//    reads one face of the acquisition (except samples at the edge of a slab's window, whose rays
//    may belong to the neighbouring face; the lookup takes the face of the actual direction).
//  - Over a whole face v_k = sigma / sqrt(1 + a^2 + b^2) has |v_k| >= 1/sqrt(3): every direction of a
//    face lies within 55 degrees of the face axis, so sigma e_k is a reference normal that tells
//    faceforward the side of every direction in the face with certainty, in any number type (see
//    acquisition.hpp).
//  - It is smooth and cheap in S: two squares, a square root and a division, no trigonometry; a
//    face region's input symbols (a, b) are the view's only inputs (group View).
//  - The sampling density varies by a factor 3^(3/2) = 5.2 between a face's centre and its corners
//    (the solid angle per unit of (a, b) is (1 + a^2 + b^2)^(-3/2)); the adaptive sampler refines
//    where the radiance needs it anyway.
// Directions on a face boundary (|v_i| = |v_k|) belong to the lower axis, as in slab_for_direction.
#include <glm/vec3.hpp>

#include "lightfield/slab_geometry.hpp"
#include "shading/vec.hpp"

namespace lightfield {

// A direction's face and its parameters there.
struct FaceCoord {
  SlabId face;
  double a = 0, b = 0;  // in [-1, 1]
};

// The two in-face axes of a face: i = (k + 1) % 3, j = (k + 2) % 3.
inline int face_axis_a(SlabId face) { return (face.axis + 1) % 3; }
inline int face_axis_b(SlabId face) { return (face.axis + 2) % 3; }

// The face of the view direction `view` (need not be unit; not zero) and its (a, b).
FaceCoord face_coord(const glm::dvec3& view);

// v(a, b) on a face, in any number type (double, aa::Interval, aa::Affine).
template <class S>
shading::Vec3<S> face_direction(SlabId face, const S& a, const S& b) {
  using shading::sqr;
  using shading::sqrt;
  const S w = 1.0 / sqrt(sqr(a) + sqr(b) + 1.0);
  S c[3];
  c[face.axis] = w * double(face.sign);
  c[face_axis_a(face)] = a * w;
  c[face_axis_b(face)] = b * w;
  return shading::Vec3<S>(c[0], c[1], c[2]);
}

inline glm::dvec3 face_direction(SlabId face, double a, double b) {
  const shading::Vec3<double> v = face_direction<double>(face, a, b);
  return {v.x, v.y, v.z};
}

}  // namespace lightfield
