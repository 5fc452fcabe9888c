// Slab placement: every ray that hits the box lies inside both windows of the slab its direction
// picks; ray <-> (s, t, u, v) round trips; orientation and rejection of bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <glm/geometric.hpp>

#include "lightfield/slab_geometry.hpp"

namespace lightfield {
namespace {

glm::dvec3 random_unit(std::mt19937_64& rng) {
  std::normal_distribution<double> n;
  for (;;) {
    const glm::dvec3 d(n(rng), n(rng), n(rng));
    if (glm::length(d) > 1e-6) return glm::normalize(d);
  }
}

TEST(SlabGeometry, SlabForDirectionPicksDominantAxisAndSide) {
  EXPECT_EQ(slab_for_direction({-1, 0, 0}), (SlabId{0, 1}));
  EXPECT_EQ(slab_for_direction({1, 0.5, -0.5}), (SlabId{0, -1}));
  EXPECT_EQ(slab_for_direction({0.1, -2, 0.3}), (SlabId{1, 1}));
  EXPECT_EQ(slab_for_direction({0, 0, 1}), (SlabId{2, -1}));
  EXPECT_EQ(slab_for_direction({0.5, 0.1, -0.7}), (SlabId{2, 1}));
  // Ties go to the lowest axis.
  EXPECT_EQ(slab_for_direction({1, -1, 0}), (SlabId{0, -1}));
  EXPECT_EQ(slab_for_direction({0, 1, 1}), (SlabId{1, -1}));
  for (SlabId id : all_slab_ids()) EXPECT_EQ(all_slab_ids()[default_slab_index(id)], id);
  EXPECT_EQ(slab_name(SlabId{1, -1}), "-y");
}

TEST(SlabGeometry, DefaultSlabsFollowTheDocumentedPlacement) {
  const Box3 box{{-1, -2, -3}, {3, 2, 1}};  // centre (1, 0, -1), half extents (2, 2, 2)
  const Box3 padded = padded_box(box);
  const double d = default_camera_distance(padded);
  EXPECT_NEAR(d, std::sqrt(48.0), 0.05);
  const auto slabs = default_slabs(box);
  ASSERT_EQ(slabs.size(), 6u);
  const glm::dvec3 h = padded.half_extent(), c = padded.center();
  const Slab& pz = slabs[default_slab_index({2, 1})];
  EXPECT_EQ(pz.id, (SlabId{2, 1}));
  // Image plane: the mid-plane z = c.z; u to the right (+x), v downwards (-y), half sizes h + h_z.
  EXPECT_NEAR(pz.image.origin.z, c.z, 1e-12);
  EXPECT_NEAR(glm::length(pz.image.edge_a - glm::dvec3(2 * (h.x + h.z), 0, 0)), 0.0, 1e-12);
  EXPECT_NEAR(glm::length(pz.image.edge_b - glm::dvec3(0, -2 * (h.y + h.z), 0)), 0.0, 1e-12);
  EXPECT_NEAR(glm::length(pz.image.point(0.5, 0.5) - c), 0.0, 1e-12);
  // Camera plane: z = c.z + D, half sizes h + h_z + D, centred over the box.
  EXPECT_NEAR(pz.camera.origin.z, c.z + d, 1e-12);
  EXPECT_NEAR(glm::length(pz.camera.edge_a), 2 * (h.x + h.z + d), 1e-12);
  EXPECT_NEAR(glm::length(pz.camera.point(0.5, 0.5) - (c + glm::dvec3(0, 0, d))), 0.0, 1e-12);
  // Looking down from +y: u along +x, v along +z (the top of the image is towards -z).
  const Slab& py = slabs[default_slab_index({1, 1})];
  EXPECT_GT(py.image.edge_a.x, 0.0);
  EXPECT_GT(py.image.edge_b.z, 0.0);
  EXPECT_NEAR(py.camera.origin.y, c.y + d, 1e-12);
  // Every slab: planes perpendicular to its axis, normal pointing towards the camera side or away,
  // camera on the slab's side.
  for (const Slab& s : slabs) {
    EXPECT_NEAR(std::abs(s.image.normal()[s.id.axis]), 1.0, 1e-12) << slab_name(s.id);
    EXPECT_NEAR(std::abs(s.camera.normal()[s.id.axis]), 1.0, 1e-12) << slab_name(s.id);
    EXPECT_GT((s.camera.origin - s.image.origin)[s.id.axis] * s.id.sign, 0.0) << slab_name(s.id);
  }
}

// The claim of the header comment, tested: a ray that hits the box crosses both windows of the slab
// its direction picks. Random boxes (flat and elongated ones included), random rays through random
// points of the box, and the extreme rays: through the corners with slopes of exactly 1.
TEST(SlabGeometry, EveryRayThatHitsTheBoxIsCovered) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  int rays = 0;
  double widest_u = 0.0;
  for (int b = 0; b < 40; ++b) {
    glm::dvec3 lo(uni(rng) * 4 - 2, uni(rng) * 4 - 2, uni(rng) * 4 - 2);
    glm::dvec3 size(uni(rng) * 3, uni(rng) * 3, uni(rng) * 3);
    if (b % 4 == 1) size.z = 0.0;  // a flat box (a plane)
    if (b % 4 == 2) size *= glm::dvec3(10.0, 0.1, 1.0);
    const Box3 box{lo, lo + size};
    const auto slabs = default_slabs(box, b % 3 == 0 ? 0.0 : 0.5 + 4.0 * uni(rng) + glm::length(size));
    auto check = [&](const glm::dvec3& through, const glm::dvec3& dir) {
      const SlabId id = slab_for_direction(dir);
      const Slab& slab = slabs[default_slab_index(id)];
      const Ray ray{through - 100.0 * dir, dir};
      const auto c = ray_to_slab(slab, ray);
      ASSERT_TRUE(c.has_value());
      EXPECT_TRUE(inside_windows(*c)) << slab_name(id) << " s=" << c->s << " t=" << c->t << " u=" << c->u
                                      << " v=" << c->v;
      widest_u = std::max({widest_u, std::abs(c->u - 0.5), std::abs(c->v - 0.5)});
      ++rays;
    };
    for (int r = 0; r < 2000; ++r) {
      const glm::dvec3 p = box.min + glm::dvec3(uni(rng), uni(rng), uni(rng)) * (box.max - box.min);
      check(p, random_unit(rng));
    }
    for (int corner = 0; corner < 8; ++corner) {
      const glm::dvec3 p(corner & 1 ? box.max.x : box.min.x, corner & 2 ? box.max.y : box.min.y,
                         corner & 4 ? box.max.z : box.min.z);
      for (int sx = -1; sx <= 1; ++sx)
        for (int sy = -1; sy <= 1; ++sy)
          for (int sz = -1; sz <= 1; ++sz)
            if (sx || sy || sz) check(p, glm::normalize(glm::dvec3(sx, sy, sz)));
    }
  }
  EXPECT_GT(rays, 80000);
  // The windows are not wastefully large: the extreme rays come close to their edges.
  EXPECT_GT(widest_u, 0.49);
}

TEST(SlabGeometry, RayAndSlabCoordinatesRoundTrip) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> uni(-0.2, 1.2);
  const auto slabs = default_slabs(Box3{{-0.3, 0.0, -1.0}, {0.7, 2.0, 0.5}});
  for (const Slab& slab : slabs) {
    for (int r = 0; r < 500; ++r) {
      const SlabCoord c{uni(rng), uni(rng), uni(rng), uni(rng)};
      const Ray ray = slab_to_ray(slab, c);
      EXPECT_NEAR(glm::length(ray.direction), 1.0, 1e-12);
      // Into the slab: away from the camera side.
      EXPECT_LT(ray.direction[slab.id.axis] * slab.id.sign, 0.0);
      EXPECT_NEAR(glm::length(ray.origin - slab.camera.point(c.s, c.t)), 0.0, 1e-12);
      // Any point of the same line gives the same coordinates.
      const Ray moved{ray.origin + 3.7 * ray.direction, -ray.direction};
      const auto back = ray_to_slab(slab, moved);
      ASSERT_TRUE(back.has_value());
      EXPECT_NEAR(back->s, c.s, 1e-12);
      EXPECT_NEAR(back->t, c.t, 1e-12);
      EXPECT_NEAR(back->u, c.u, 1e-12);
      EXPECT_NEAR(back->v, c.v, 1e-12);
    }
  }
}

TEST(SlabGeometry, RejectsBadInput) {
  const Box3 box{{0, 0, 0}, {1, 2, 3}};
  EXPECT_THROW(make_slab(box, SlabId{2, 1}, 1.5), std::invalid_argument);  // camera plane inside the box
  EXPECT_NO_THROW(make_slab(box, SlabId{2, 1}, 1.6));
  EXPECT_THROW(make_slab(box, SlabId{3, 1}, 5.0), std::invalid_argument);
  EXPECT_THROW(default_slabs(Box3{{1, 0, 0}, {0, 1, 1}}), std::invalid_argument);
  EXPECT_THROW(default_slabs(Box3{{0, 0, 0}, {INFINITY, 1, 1}}), std::invalid_argument);
  // A ray parallel to the planes has no coordinates.
  const Slab slab = make_slab(box, SlabId{2, 1}, 4.0);
  EXPECT_FALSE(ray_to_slab(slab, Ray{{0, 0, 10}, {1, 0, 0}}).has_value());
  // A single point still gets non-degenerate slabs.
  EXPECT_NO_THROW(default_slabs(Box3{{1, 1, 1}, {1, 1, 1}}));
}

}  // namespace
}  // namespace lightfield
