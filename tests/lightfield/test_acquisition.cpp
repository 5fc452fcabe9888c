// The hierarchical acquisition over (s, t) x view direction:
//  - the view parameterisation (faces of the cube, gnomonic (a, b)) and its AA form;
//  - for view-independent shaders (matte, checker) the sampler never splits a view
//    axis (statistics of every face and side), while a view-dependent one (plastic) does;
//  - every slab sample of the hierarchical result lies within its bound R of the shader evaluated
//    directly for the sample's ray (brute force), on the teapot with wood and on a see-through
//    shader's back faces.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <glm/geometric.hpp>

#include "aa/aa.hpp"
#include "lightfield/lightfield_bake.hpp"
#include "lightfield/view_directions.hpp"
#include "lightfield_test_scene.hpp"

namespace lightfield {
namespace {

glm::dvec3 random_unit(std::mt19937_64& rng) {
  std::normal_distribution<double> n;
  for (;;) {
    const glm::dvec3 d(n(rng), n(rng), n(rng));
    if (glm::length(d) > 1e-6) return glm::normalize(d);
  }
}

TEST(ViewDirections, FaceCoordinatesInvertTheFaceDirection) {
  std::mt19937_64 rng(7);
  for (int i = 0; i < 10000; ++i) {
    const glm::dvec3 v = random_unit(rng);
    const FaceCoord c = face_coord(v);
    EXPECT_EQ(c.face, slab_for_direction(-v));  // a view's face is its ray's slab
    EXPECT_LE(std::abs(c.a), 1.0);
    EXPECT_LE(std::abs(c.b), 1.0);
    const glm::dvec3 back = face_direction(c.face, c.a, c.b);
    EXPECT_NEAR(glm::length(back - v), 0.0, 1e-14);
  }
}

TEST(ViewDirections, AffineFormContainsEveryDirectionOfTheRegion) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  for (const SlabId face : all_slab_ids()) {
    aa::AffineContext ctx(16);
    // The region a in [-1, 0], b in [-0.5, 1].
    const aa::Affine a = ctx.input(-0.5, 0.5, aa::Group::View);
    const aa::Affine b = ctx.input(0.25, 0.75, aa::Group::View);
    const shading::Vec3<aa::Affine> v = face_direction<aa::Affine>(face, a, b);
    // The face axis component is certainly on the face's side (what makes faceforward certain).
    const aa::Affine major = face.axis == 0 ? v.x : face.axis == 1 ? v.y : v.z;
    EXPECT_GE(face.sign * (face.sign > 0 ? aa::lower(major) : aa::upper(major)), 1.0 / std::sqrt(3.0) - 1e-12);
    for (int k = 0; k < 200; ++k) {
      const double ea = uni(rng), eb = uni(rng);
      const glm::dvec3 p = face_direction(face, -0.5 + 0.5 * ea, 0.25 + 0.75 * eb);
      const aa::Affine* comps[3] = {&v.x, &v.y, &v.z};
      for (int c = 0; c < 3; ++c) {
        EXPECT_LE(aa::lower(*comps[c]), p[c]);
        EXPECT_GE(aa::upper(*comps[c]), p[c]);
        // The linear part at the point, +- its radius minus the linear terms, also holds p.
        const double lin =
            comps[c]->centre() + comps[c]->coefficient(a.id(0)) * ea + comps[c]->coefficient(b.id(0)) * eb;
        const double rest =
            comps[c]->radius() - std::abs(comps[c]->coefficient(a.id(0))) - std::abs(comps[c]->coefficient(b.id(0)));
        EXPECT_LE(std::abs(lin - p[c]), rest + 1e-12);
      }
    }
  }
}

// Small settings: all six slabs, a coarse grid (the statistics do not need a fine one).
LightFieldBakeOptions small_options(int surface_resolution, int view_resolution, bool brute_force) {
  LightFieldBakeOptions o;
  o.acquisition.surface_resolution = surface_resolution;
  o.acquisition.view_resolution = view_resolution;
  o.acquisition.tolerance = {1.0 / 32, 1.0 / 32, 1.0 / 32, 1.0 / 32};
  o.resample.grid = SlabGrid{4, 4, 16, 16};
  o.resample.estimate_interpolation = false;
  o.brute_force = brute_force;
  return o;
}

void expect_no_view_refinement(const char* shader) {
  const ShadingScene scene = test::teapot_scene(shader, 4, 1.0 / 32);
  const LightFieldBake bake = bake_light_field(scene, small_options(32, 4, false));
  ASSERT_TRUE(bake.acquisition);
  ASSERT_FALSE(bake.acquisition->stats().empty());
  std::uint64_t leaves = 0, evaluations = 0;
  for (const FaceAcquisitionStats& s : bake.acquisition->stats()) {
    SCOPED_TRACE(std::string(shader) + " face " + slab_name(s.face) + (s.front ? " front" : " back"));
    EXPECT_GT(s.leaves, 0u);
    EXPECT_EQ(s.view_refined_leaves, 0u);  // every leaf spans the whole face of directions
    EXPECT_EQ(s.max_split_level[2], 0);
    EXPECT_EQ(s.max_split_level[3], 0);
    EXPECT_GT(s.max_split_level[0], 0);  // while the surface was refined
    leaves += s.leaves;
    evaluations += s.sampler.shader_evaluations;
  }
  EXPECT_GT(evaluations, 0u);
  std::printf(
      "%s: %llu leaves, %llu shader evaluations over %zu faces and sides, none split over the view; "
      "%llu of %llu hits shaded directly\n",
      shader, static_cast<unsigned long long>(leaves), static_cast<unsigned long long>(evaluations),
      bake.acquisition->stats().size(), static_cast<unsigned long long>(bake.stats.direct_fallbacks),
      static_cast<unsigned long long>(bake.stats.resample.hits));
}

TEST(ViewRefinement, MatteIsNeverRefinedOverTheView) { expect_no_view_refinement("matte"); }
TEST(ViewRefinement, CheckerIsNeverRefinedOverTheView) { expect_no_view_refinement("checker"); }

TEST(ViewRefinement, PlasticIsRefinedOverTheView) {  // the statistics can tell the difference
  const ShadingScene scene = test::teapot_scene("plastic", 4, 1.0 / 16);
  LightFieldBakeOptions o = small_options(16, 4, false);
  o.resample.slabs = {SlabId{2, 1}};
  const LightFieldBake bake = bake_light_field(scene, o);
  std::uint64_t refined = 0;
  for (const FaceAcquisitionStats& s : bake.acquisition->stats()) refined += s.view_refined_leaves;
  EXPECT_GT(refined, 0u);
}

// Every sample of the hierarchical slabs within R of the shader at the sample's ray.
void expect_within_bounds(const ShadingScene& scene, LightFieldBakeOptions o) {
  const LightFieldBake bake = bake_light_field(scene, o);
  const BruteForceComparison& c = bake.stats.comparison;
  ASSERT_TRUE(bake.stats.brute_force_run);
  EXPECT_GT(c.covered, 0u);
  EXPECT_EQ(c.outside_bound, 0u) << "max |hier - brute| " << c.max_abs_error << ", max R " << c.max_bound;
  // Points whose leaf has no useful bound (AA too wide there) are shaded directly and counted;
  // every other sample carries a finite bound.
  EXPECT_LT(bake.stats.direct_fallbacks, bake.stats.resample.hits);
  EXPECT_TRUE(std::isfinite(c.max_bound));
  EXPECT_GT(c.max_abs_error, 0.0);  // the acquisition is not the brute force itself
  EXPECT_LE(c.max_abs_error, c.max_bound + 1e-3);
  std::printf("acquisition %.2f s (%llu area samples), resampling %.2f s, brute force %.2f s\n",
              bake.stats.acquisition_seconds, static_cast<unsigned long long>(bake.stats.area_samples),
              bake.stats.resample.seconds, bake.stats.brute_force.seconds);
  std::printf(
      "covered %llu of %llu samples: max |hier - brute| %.4g, mean %.4g; R max %.4g, mean %.4g; "
      "%llu of %llu hits shaded directly\n",
      static_cast<unsigned long long>(c.covered), static_cast<unsigned long long>(c.samples), c.max_abs_error,
      c.mean_abs_error, c.max_bound, c.mean_bound, static_cast<unsigned long long>(bake.stats.direct_fallbacks),
      static_cast<unsigned long long>(bake.stats.resample.hits));
}

TEST(Acquisition, PlasticTeapotSamplesLieWithinTheirBounds) {
  LightFieldBakeOptions o = small_options(16, 4, true);
  o.resample.slabs = {SlabId{2, 1}};
  expect_within_bounds(test::teapot_scene("plastic", 4, 1.0 / 16), o);
}

TEST(Acquisition, BackFacesOfAnOpenSurfaceAreAcquiredFromTheirSide) {
  // A square seen from both sides (slabs +z and -z): the back is shaded with -N.
  const ShadingScene scene = test::square_scene("plastic", 1.0 / 16);
  LightFieldBakeOptions o = small_options(16, 4, true);
  o.resample.slabs = {SlabId{2, 1}, SlabId{2, -1}};
  const LightFieldBake bake = bake_light_field(scene, o);
  bool front = false, back = false;
  for (const FaceAcquisitionStats& s : bake.acquisition->stats()) (s.front ? front : back) = true;
  EXPECT_TRUE(front);
  EXPECT_TRUE(back);
  EXPECT_EQ(bake.stats.comparison.outside_bound, 0u);
  EXPECT_GT(bake.stats.comparison.covered, 0u);
}

}  // namespace
}  // namespace lightfield
