#pragma once
// Two-plane light-field slabs around a bounding box: where the planes are, which slab a ray uses,
// and the conversions ray <-> (s, t, u, v).
//
// A slab is a pair of parallel rectangles: the camera plane (parameters s, t) and the image plane
// (parameters u, v), each parameter in [0, 1] across its rectangle. A line through the scene is the
// pair of points where it crosses the two planes (Levoy and Hanrahan 1996).
//
// Default placement (six slabs, one per face of the box; see default_slabs):
//   Let the box have centre c and half extents h. The slab "+x" holds the rays that look at the box
//   from the +x side: rays whose direction d has its largest component along x (|d_x| >= |d_y|,
//   |d_z|) with d_x < 0. Its image plane is the box's mid-plane x = c_x; its camera plane is the
//   parallel plane x = c_x + D, outside the box (D > h_x; default D = the box's diagonal).
//   Window sizes: such a ray has slopes |d_y / d_x| <= 1 and |d_z / d_x| <= 1, and it meets the box
//   somewhere with |x - c_x| <= h_x, so it crosses the mid-plane within h_y + h_x of c_y (and within
//   h_z + h_x of c_z), and the camera plane within h_y + h_x + D (h_z + h_x + D). The image window has
//   half sizes (h_y + h_x, h_z + h_x), the camera window (h_y + h_x + D, h_z + h_x + D): every ray
//   that hits the box crosses both windows of the slab its direction picks. The same holds for the
//   other five faces with the axes permuted.
//   Cost of the finite camera plane: an image-plane point only uses the camera samples within D of
//   it on each axis (slopes up to 1), a fraction D / (W + D) of the camera window per axis (W the
//   image window's half size); the rest hold rays that a neighbouring slab serves. A larger D spends
//   more camera samples on rays that are used; an eye on the camera plane (distance D from the
//   mid-plane) sees every ray of its image through one (s, t), exactly at a sample or between them.
//   Picking a slab: the axis of the direction's largest absolute component (the lowest axis on a
//   tie), and the side the ray comes from (the sign opposite to that component): slab_for_direction.
//   Orientation: each slab's edges follow a camera that looks into the box from its side, edge u
//   (and s) to the right, edge v (and t) downwards, with +Y up (for the +y and -y slabs, -Z resp. +Z
//   is up), so a layer reads like a photograph taken from that side.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace lightfield {

// An axis-aligned box in world space.
struct Box3 {
  glm::dvec3 min{0.0};
  glm::dvec3 max{0.0};

  glm::dvec3 center() const { return 0.5 * (min + max); }
  glm::dvec3 half_extent() const { return 0.5 * (max - min); }
  // True when min <= max on every axis and all coordinates are finite.
  bool valid() const;
};

// Which face of the box a slab looks from: the camera plane lies on the `sign` side of `axis`.
struct SlabId {
  int axis = 0;  // 0 = x, 1 = y, 2 = z
  int sign = 1;  // +1 or -1
  bool operator==(const SlabId&) const = default;
};
// "+x", "-x", "+y", "-y", "+z", "-z".
std::string slab_name(SlabId id);
// The position of a slab in the default order +x, -x, +y, -y, +z, -z (0..5).
int default_slab_index(SlabId id);
// The six slab ids in the default order.
std::array<SlabId, 6> all_slab_ids();

// The slab that holds rays of direction `direction` (need not be unit; must not be zero).
SlabId slab_for_direction(const glm::dvec3& direction);

// A rectangle in space: point(a, b) = origin + a * edge_a + b * edge_b, with a, b in [0, 1] on the
// rectangle. The two edges are orthogonal.
struct PlaneRect {
  glm::dvec3 origin{0.0};
  glm::dvec3 edge_a{0.0};
  glm::dvec3 edge_b{0.0};

  glm::dvec3 point(double a, double b) const { return origin + a * edge_a + b * edge_b; }
  // Unit normal, cross(edge_a, edge_b) normalised.
  glm::dvec3 normal() const;
  // Parameters (a, b) of a point on the plane (orthogonal projection onto the edges).
  glm::dvec2 params(const glm::dvec3& p) const;
};

struct Slab {
  SlabId id;
  PlaneRect camera;  // (s, t): edge_a = s edge, edge_b = t edge
  PlaneRect image;   // (u, v): edge_a = u edge, edge_b = v edge
};

// A ray (or the line it lies on): points origin + t * direction.
struct Ray {
  glm::dvec3 origin{0.0};
  glm::dvec3 direction{0.0, 0.0, -1.0};
};

// Where a line crosses a slab's planes: (s, t) on the camera plane, (u, v) on the image plane.
struct SlabCoord {
  double s = 0, t = 0, u = 0, v = 0;
};

// The default distance between the image and camera planes: the box's diagonal.
double default_camera_distance(const Box3& box);

// The box the default slabs are built on: `box` grown by a small margin (1e-3 of its diagonal on
// every side) so that rays grazing the original box and flat boxes (a plane) are still covered.
Box3 padded_box(const Box3& box);

// One slab of the default placement around `box` (the box is used as given; default_slabs pads it).
// Throws std::invalid_argument if the box is invalid or the camera plane would not lie outside it
// (camera_distance <= the box's half extent along the slab's axis).
Slab make_slab(const Box3& box, SlabId id, double camera_distance);

// The six default slabs (order +x, -x, +y, -y, +z, -z) around padded_box(box); camera_distance <= 0
// picks default_camera_distance of the padded box.
std::vector<Slab> default_slabs(const Box3& box, double camera_distance = 0.0);

// Where the line of `ray` crosses the slab's two planes. Empty if the line is (nearly) parallel to
// the planes. The parameters may lie outside [0, 1] (the line misses a window).
std::optional<SlabCoord> ray_to_slab(const Slab& slab, const Ray& ray);

// The ray of slab coordinates: origin on the camera plane at (s, t), unit direction towards the image
// plane point (u, v) (into the slab, away from its camera side).
Ray slab_to_ray(const Slab& slab, const SlabCoord& coord);

// True when every parameter lies in [0, 1].
bool inside_windows(const SlabCoord& coord);

}  // namespace lightfield
