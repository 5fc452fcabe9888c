// BVH ray casting against brute force (identical hits), against the analytic sphere, on the real
// glTF samples, watertightness at shared edges and vertices, and attribute interpolation.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <random>

#include <glm/geometric.hpp>

#include "lightfield/bvh.hpp"
#include "test_meshes.hpp"

namespace lightfield {
namespace {

const std::filesystem::path kSamples = std::filesystem::path(SHADEBAKE_SHARED_DIR) / "gltf-samples";

glm::dvec3 random_unit(std::mt19937_64& rng) {
  std::normal_distribution<double> n;
  for (;;) {
    const glm::dvec3 d(n(rng), n(rng), n(rng));
    if (glm::length(d) > 1e-6) return glm::normalize(d);
  }
}

// Rays aimed at random points of the box grown by `margin` (so some miss), from outside it.
std::vector<Ray> random_rays(const Box3& box, double margin, int count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  const glm::dvec3 lo = box.min - glm::dvec3(margin), hi = box.max + glm::dvec3(margin);
  const double far = 2.0 * glm::length(hi - lo) + 1.0;
  std::vector<Ray> rays;
  for (int i = 0; i < count; ++i) {
    const glm::dvec3 target = lo + glm::dvec3(uni(rng), uni(rng), uni(rng)) * (hi - lo);
    const glm::dvec3 dir = random_unit(rng);
    // Some rays start inside the box (they hit from the inside, both sides count).
    const double back = i % 5 == 0 ? 0.0 : far;
    rays.push_back(Ray{target - back * dir, dir});
  }
  return rays;
}

// BVH and brute force give the same answer for every ray; returns the number of hits.
int expect_same_as_brute_force(const TriangleMesh& mesh, const std::vector<Ray>& rays) {
  const Bvh bvh(mesh);
  int hits = 0;
  for (const Ray& ray : rays) {
    const auto a = bvh.intersect(ray);
    const auto b = intersect_brute_force(mesh, ray);
    EXPECT_EQ(a.has_value(), b.has_value());
    if (!a || !b) continue;
    ++hits;
    EXPECT_EQ(a->t, b->t);
    if (a->triangle == b->triangle) {
      EXPECT_EQ(a->barycentric, b->barycentric);
      EXPECT_EQ(a->position, b->position);
    }
    // The hit lies on the ray and inside its triangle.
    EXPECT_NEAR(glm::length(a->position - (ray.origin + a->t * ray.direction)), 0.0, 1e-9 * (1.0 + a->t));
    EXPECT_GE(a->barycentric.x, 0.0);
    EXPECT_GE(a->barycentric.y, 0.0);
    EXPECT_GE(a->barycentric.z, 0.0);
    EXPECT_NEAR(a->barycentric.x + a->barycentric.y + a->barycentric.z, 1.0, 1e-12);
  }
  return hits;
}

TEST(Bvh, SphereMatchesBruteForce) {
  const TriangleMesh sphere = test::make_sphere({0.3, -0.2, 0.1}, 1.5, 48, 24);
  const Bvh bvh(sphere);
  EXPECT_GT(bvh.node_count(), 100u);
  const int hits = expect_same_as_brute_force(sphere, random_rays(bounds(sphere), 0.5, 6000, 1));
  EXPECT_GT(hits, 2000);
  EXPECT_LT(hits, 6000);
}

TEST(Bvh, TriangleSoupMatchesBruteForce) {
  // Overlapping random triangles of all sizes: many ties of the nearest hit across leaves.
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  TriangleMesh soup;
  for (int i = 0; i < 3000; ++i) {
    const glm::dvec3 c(uni(rng), uni(rng), uni(rng));
    const double size = i % 10 == 0 ? 0.8 : 0.05;
    for (int k = 0; k < 3; ++k) {
      soup.positions.push_back(from_glm(c + size * glm::dvec3(uni(rng), uni(rng), uni(rng))));
      soup.indices.push_back(static_cast<std::uint32_t>(soup.positions.size() - 1));
    }
  }
  const int hits = expect_same_as_brute_force(soup, random_rays(bounds(soup), 0.2, 3000, 2));
  EXPECT_GT(hits, 1000);
}

// Independent check of what the hit means: the analytic sphere. Tessellation puts the mesh between
// the inscribed and the circumscribed radius.
TEST(Bvh, SphereHitsAgreeWithTheAnalyticSphere) {
  const glm::dvec3 center(0.3, -0.2, 0.1);
  const double radius = 1.5;
  const int segments = 64, rings = 32;
  const TriangleMesh sphere = test::make_sphere(center, radius, segments, rings);
  const Bvh bvh(sphere);
  // Smallest distance from the centre to the mesh: every triangle's plane is at least this far.
  const double inner = radius * std::cos(std::numbers::pi / segments) * std::cos(std::numbers::pi / rings);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  int hits = 0, misses = 0;
  for (int i = 0; i < 4000; ++i) {
    const glm::dvec3 dir = random_unit(rng);
    // Aim at a random distance from the centre, 0 .. 1.3 radii.
    glm::dvec3 side = glm::normalize(glm::cross(dir, random_unit(rng)));
    const double offset = 1.3 * radius * uni(rng);
    const Ray ray{center + offset * side - 10.0 * dir, dir};
    const auto hit = bvh.intersect(ray);
    if (offset < inner * 0.999) {
      ASSERT_TRUE(hit.has_value()) << offset;
    }
    if (offset > radius * 1.001) {
      EXPECT_FALSE(hit.has_value()) << offset;
    }
    if (!hit) {
      ++misses;
      continue;
    }
    ++hits;
    const double r = glm::length(hit->position - center);
    EXPECT_GE(r, inner * (1 - 1e-6));
    EXPECT_LE(r, radius * (1 + 1e-6));
    // Nearest hit: the front side, where the normal faces the ray.
    EXPECT_LT(glm::dot(hit->normal, dir), 1e-9);
    const glm::dvec3 n = glm::normalize(hit->position - center);
    EXPECT_GT(glm::dot(hit->normal, n), std::cos(2.0 * std::numbers::pi / rings));
    EXPECT_NEAR(glm::length(hit->normal), 1.0, 1e-12);
    // Texture coordinates follow the sphere's parameterisation (away from the seam and the poles).
    const double theta = std::acos(std::clamp(n.y, -1.0, 1.0));
    double phi = std::atan2(n.x, n.z);
    if (phi < 0) phi += 2.0 * std::numbers::pi;
    if (theta > 0.2 && theta < std::numbers::pi - 0.2 && phi > 0.2 && phi < 2.0 * std::numbers::pi - 0.2) {
      EXPECT_NEAR(hit->texcoord.x, phi / (2.0 * std::numbers::pi), 0.5 / segments);
      EXPECT_NEAR(hit->texcoord.y, theta / std::numbers::pi, 0.5 / rings);
    }
  }
  EXPECT_GT(hits, 1000);
  EXPECT_GT(misses, 100);
}

// Rays through the mesh's vertices and edge midpoints never slip through the cracks.
TEST(Bvh, WatertightAtSharedEdgesAndVertices) {
  const TriangleMesh sphere = test::make_sphere({0, 0, 0}, 1.0, 32, 16);
  const Bvh bvh(sphere);
  int tested = 0;
  for (std::size_t tri = 0; tri < sphere.triangle_count(); ++tri) {
    for (int e = 0; e < 3; ++e) {
      const glm::dvec3 a = to_glm(sphere.positions[sphere.indices[3 * tri + e]]);
      const glm::dvec3 b = to_glm(sphere.positions[sphere.indices[3 * tri + (e + 1) % 3]]);
      for (const glm::dvec3& target : {a, 0.5 * (a + b), 0.25 * a + 0.75 * b}) {
        // From outside, towards the centre through the target.
        const glm::dvec3 dir = glm::normalize(-target);
        const Ray ray{target - 3.0 * dir, dir};
        ASSERT_TRUE(bvh.intersect(ray).has_value()) << "triangle " << tri << " edge " << e;
        ++tested;
      }
    }
  }
  EXPECT_GT(tested, 8000);
}

TEST(Bvh, InterpolatesAttributesAtTheHit) {
  TriangleMesh tri;
  tri.positions = {{0, 0, 0}, {2, 0, 0}, {0, 2, 0}};
  tri.normals = {{0, 0, 1}, {1, 0, 1}, {0, 1, 1}};
  tri.texcoords = {{0.1, 0.2}, {0.9, 0.2}, {0.1, 0.8}};
  tri.indices = {0, 1, 2};
  const Bvh bvh(tri);
  // Barycentrics (0.5, 0.25, 0.25): the point (0.5, 0.5, 0).
  const auto hit = bvh.intersect(Ray{{0.5, 0.5, 3.0}, {0, 0, -1}});
  ASSERT_TRUE(hit.has_value());
  EXPECT_EQ(hit->triangle, 0u);
  EXPECT_NEAR(hit->t, 3.0, 1e-12);
  EXPECT_NEAR(hit->barycentric.x, 0.5, 1e-12);
  EXPECT_NEAR(hit->barycentric.y, 0.25, 1e-12);
  EXPECT_NEAR(hit->barycentric.z, 0.25, 1e-12);
  EXPECT_NEAR(glm::length(hit->position - glm::dvec3(0.5, 0.5, 0.0)), 0.0, 1e-12);
  EXPECT_NEAR(hit->texcoord.x, 0.5 * 0.1 + 0.25 * 0.9 + 0.25 * 0.1, 1e-12);
  EXPECT_NEAR(hit->texcoord.y, 0.5 * 0.2 + 0.25 * 0.2 + 0.25 * 0.8, 1e-12);
  const glm::dvec3 n = glm::normalize(glm::dvec3(0.25, 0.25, 1.0));
  EXPECT_NEAR(glm::length(hit->normal - n), 0.0, 1e-12);
  EXPECT_NEAR(glm::length(hit->geometric_normal - glm::dvec3(0, 0, 1)), 0.0, 1e-12);
  // Behind the origin, beyond t_max, and off the triangle: misses.
  EXPECT_FALSE(bvh.intersect(Ray{{0.5, 0.5, 3.0}, {0, 0, 1}}).has_value());
  EXPECT_FALSE(bvh.intersect(Ray{{0.5, 0.5, 3.0}, {0, 0, -1}}, 2.9).has_value());
  EXPECT_FALSE(bvh.intersect(Ray{{1.5, 1.5, 3.0}, {0, 0, -1}}).has_value());
  // The back side counts too.
  EXPECT_TRUE(bvh.intersect(Ray{{0.5, 0.5, -1.0}, {0, 0, 1}}).has_value());
}

TEST(Bvh, RejectsInconsistentMeshes) {
  TriangleMesh bad;
  bad.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  bad.indices = {0, 1, 3};
  EXPECT_THROW(Bvh{bad}, std::invalid_argument);
  bad.indices = {0, 1};
  EXPECT_THROW(Bvh{bad}, std::invalid_argument);
  bad.indices = {0, 1, 2};
  bad.normals = {{0, 0, 1}};
  EXPECT_THROW(Bvh{bad}, std::invalid_argument);
  EXPECT_THROW(Bvh{TriangleMesh{}}, std::invalid_argument);
}

struct GltfCase {
  const char* file;
  std::size_t triangles;
  Box3 bounds;  // world space, node transforms applied
};

class BvhOnGltfSamples : public ::testing::TestWithParam<GltfCase> {};

TEST_P(BvhOnGltfSamples, MatchesBruteForceInWorldSpace) {
  const GltfCase& c = GetParam();
  const TriangleMesh mesh = test::load_gltf_mesh(kSamples / c.file);
  EXPECT_EQ(mesh.triangle_count(), c.triangles);
  const Box3 b = bounds(mesh);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(b.min[i], c.bounds.min[i], 1e-5) << c.file << " axis " << i;
    EXPECT_NEAR(b.max[i], c.bounds.max[i], 1e-5) << c.file << " axis " << i;
  }
  const int hits = expect_same_as_brute_force(mesh, random_rays(b, 0.3, 3000, 9));
  EXPECT_GT(hits, 300) << c.file;
}

INSTANTIATE_TEST_SUITE_P(
    Samples, BvhOnGltfSamples,
    ::testing::Values(
        // Box: a node matrix (a rotation of -90 degrees about x) over a unit cube.
        GltfCase{"Box/glTF-Embedded/Box.gltf", 12, {{-0.5, -0.5, -0.5}, {0.5, 0.5, 0.5}}},
        GltfCase{"BoxTextured/glTF/BoxTextured.gltf", 12, {{-0.5, -0.5, -0.5}, {0.5, 0.5, 0.5}}},
        GltfCase{"BoxTextured/glTF-Binary/BoxTextured.glb", 12, {{-0.5, -0.5, -0.5}, {0.5, 0.5, 0.5}}},
        GltfCase{"Cube/Cube.gltf", 12, {{-1, -1, -1}, {1, 1, 1}}},
        // SimpleMeshes: one triangle instanced by two nodes, the second translated by +1 in x.
        GltfCase{"SimpleMeshes/glTF-Embedded/SimpleMeshes.gltf", 2, {{0, 0, 0}, {2, 1, 0}}},
        GltfCase{"TriangleWithoutIndices/glTF-Embedded/TriangleWithoutIndices.gltf", 1, {{0, 0, 0}, {1, 1, 0}}},
        // The sparse accessor moves some vertices of a flat grid up to y = 4 (the bounds show it).
        GltfCase{"SimpleSparseAccessor/glTF-Embedded/SimpleSparseAccessor.gltf", 12, {{0, 0, 0}, {6, 4, 0}}}),
    [](const auto& info) {
      std::string name = std::filesystem::path(info.param.file).filename().string();
      for (char& ch : name)
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
      return name;
    });

}  // namespace
}  // namespace lightfield
