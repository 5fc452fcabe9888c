#include "lightfield/slab_geometry.hpp"

#include <cmath>
#include <stdexcept>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

namespace lightfield {

bool Box3::valid() const {
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(min[i]) || !std::isfinite(max[i]) || min[i] > max[i]) return false;
  }
  return true;
}

std::string slab_name(SlabId id) {
  static const char* axes = "xyz";
  return std::string(id.sign > 0 ? "+" : "-") + axes[id.axis];
}

int default_slab_index(SlabId id) { return 2 * id.axis + (id.sign > 0 ? 0 : 1); }

std::array<SlabId, 6> all_slab_ids() {
  return {SlabId{0, 1}, SlabId{0, -1}, SlabId{1, 1}, SlabId{1, -1}, SlabId{2, 1}, SlabId{2, -1}};
}

SlabId slab_for_direction(const glm::dvec3& d) {
  int axis = 0;
  if (std::abs(d.y) > std::abs(d[axis])) axis = 1;
  if (std::abs(d.z) > std::abs(d[axis])) axis = 2;
  // A ray travelling towards -axis comes from the + side.
  return SlabId{axis, d[axis] < 0.0 ? 1 : -1};
}

glm::dvec3 PlaneRect::normal() const { return glm::normalize(glm::cross(edge_a, edge_b)); }

glm::dvec2 PlaneRect::params(const glm::dvec3& p) const {
  const glm::dvec3 q = p - origin;
  return {glm::dot(q, edge_a) / glm::dot(edge_a, edge_a), glm::dot(q, edge_b) / glm::dot(edge_b, edge_b)};
}

double default_camera_distance(const Box3& box) { return glm::length(box.max - box.min); }

Box3 padded_box(const Box3& box) {
  const double margin = 1e-3 * glm::length(box.max - box.min);
  // A box that is a single point still gets a non-zero size.
  const double pad = margin > 0.0 ? margin : 1e-3;
  return Box3{box.min - glm::dvec3(pad), box.max + glm::dvec3(pad)};
}

namespace {

glm::dvec3 axis_vector(int axis) {
  glm::dvec3 e(0.0);
  e[axis] = 1.0;
  return e;
}

// Right and down directions of a camera looking into the box from the slab's side.
void slab_frame(SlabId id, glm::dvec3& right, glm::dvec3& down) {
  const glm::dvec3 view = -double(id.sign) * axis_vector(id.axis);
  // +Y is up, except when looking along Y: then the top of the image is towards -Z (looking down
  // from +y) or +Z (looking up from -y).
  const glm::dvec3 up = id.axis == 1 ? glm::dvec3(0.0, 0.0, -double(id.sign)) : glm::dvec3(0.0, 1.0, 0.0);
  right = glm::cross(view, up);
  down = -up;
}

}  // namespace

Slab make_slab(const Box3& box, SlabId id, double camera_distance) {
  if (!box.valid()) throw std::invalid_argument("light-field slab: invalid bounding box");
  if (id.axis < 0 || id.axis > 2 || (id.sign != 1 && id.sign != -1))
    throw std::invalid_argument("light-field slab: invalid slab id");
  const glm::dvec3 c = box.center();
  const glm::dvec3 h = box.half_extent();
  const double ha = h[id.axis];
  if (!(camera_distance > ha) || !std::isfinite(camera_distance))
    throw std::invalid_argument("light-field slab " + slab_name(id) +
                                ": the camera plane must lie outside the box (distance " +
                                std::to_string(camera_distance) + " <= half extent " + std::to_string(ha) + ")");
  glm::dvec3 right, down;
  slab_frame(id, right, down);
  // Half sizes of the image window: the box's half extent along the edge plus its half extent along
  // the slab axis (slopes up to 1 over the half depth), see the header comment.
  const double w_right = glm::dot(glm::abs(right), h) + ha;
  const double w_down = glm::dot(glm::abs(down), h) + ha;
  const double v_right = w_right + camera_distance;
  const double v_down = w_down + camera_distance;

  Slab slab;
  slab.id = id;
  slab.image.origin = c - w_right * right - w_down * down;
  slab.image.edge_a = 2.0 * w_right * right;
  slab.image.edge_b = 2.0 * w_down * down;
  const glm::dvec3 camera_center = c + double(id.sign) * camera_distance * axis_vector(id.axis);
  slab.camera.origin = camera_center - v_right * right - v_down * down;
  slab.camera.edge_a = 2.0 * v_right * right;
  slab.camera.edge_b = 2.0 * v_down * down;
  return slab;
}

std::vector<Slab> default_slabs(const Box3& box, double camera_distance) {
  if (!box.valid()) throw std::invalid_argument("light-field slabs: invalid bounding box");
  const Box3 padded = padded_box(box);
  const double distance = camera_distance > 0.0 ? camera_distance : default_camera_distance(padded);
  std::vector<Slab> slabs;
  for (SlabId id : all_slab_ids()) slabs.push_back(make_slab(padded, id, distance));
  return slabs;
}

std::optional<SlabCoord> ray_to_slab(const Slab& slab, const Ray& ray) {
  const glm::dvec3 n = slab.image.normal();
  const double dn = glm::dot(ray.direction, n);
  // Parallel (or nearly): the line never crosses the planes at a usable point.
  if (!(std::abs(dn) > 1e-12 * glm::length(ray.direction))) return std::nullopt;
  const double t_image = glm::dot(slab.image.origin - ray.origin, n) / dn;
  const double t_camera = glm::dot(slab.camera.origin - ray.origin, n) / dn;
  const glm::dvec2 uv = slab.image.params(ray.origin + t_image * ray.direction);
  const glm::dvec2 st = slab.camera.params(ray.origin + t_camera * ray.direction);
  return SlabCoord{st.x, st.y, uv.x, uv.y};
}

Ray slab_to_ray(const Slab& slab, const SlabCoord& c) {
  const glm::dvec3 from = slab.camera.point(c.s, c.t);
  const glm::dvec3 to = slab.image.point(c.u, c.v);
  return Ray{from, glm::normalize(to - from)};
}

bool inside_windows(const SlabCoord& c) {
  auto in = [](double x) { return x >= 0.0 && x <= 1.0; };
  return in(c.s) && in(c.t) && in(c.u) && in(c.v);
}

}  // namespace lightfield
