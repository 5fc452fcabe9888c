#pragma once
// Which products a material needs (`bake auto`): does its shading depend on the view direction
// (then it needs a light field) or on the light direction (then it needs a BRDF fit)?
//
// The answer has two halves that never guess:
//  - Dependent: a witness. Two point samples (double) at the same surface point, both directions
//    in front of the surface, that differ by more than rounding could explain. Searched first at
//    random points (cheap), then inside the regions the proof could not settle.
//  - Independent: a proof by provenance. The shader is evaluated in affine arithmetic over tiles
//    of texture space times cells of directions, the directions given as input symbols of their
//    group (aa::Group::View or Light); a tile is proven when no channel of the result depends on
//    that group (aa::depends_on: no term and no error contribution came from those inputs, so the
//    computation over the tile is the same for every direction of the cell). Where a result does
//    depend on the group (an uncertain comparison such as faceforward's, or a real dependence), the
//    tile or the direction cell is split (by provenance: the group with the larger width) until it
//    is proven, a witness turns up, or the finest level is reached.
//
// The direction domain. A tile's directions are given in the frame of its geometric normal n at
// the tile's centre, as w = n + a t + b b over the disk a^2 + b^2 <= cot^2(min_elevation): every
// direction at least min_elevation above the tile's tangent plane (gnomonic coordinates: w . Ng is
// affine in a, b, so "in front of the surface" costs the affine forms nothing). Starting tiles are
// refined until the normal turns by at most half the minimum elevation inside them, so every
// direction of the disk lies in front of every point of the tile. Directions closer to the tangent
// plane are not analysed: at a grazing view faceforward's choice of side is uncertain over any
// finite tile, and seen from behind a surface shows its other side, which the texture product does
// not hold either. The light analysis varies the light direction (one distant light of unit
// intensity, as the BRDF fit sees it) and the view direction together; the view analysis keeps the
// scene's lights.
//
// A verdict "independent" allows an unproven remainder of at most max_unproven_fraction of the
// analysed domain (tiles at the finest level around points where the parametrisation is singular,
// such as a sphere's poles, in which the witness search found nothing); the fraction is reported.
// Otherwise, without a witness, the verdict is "undecided" and the product is built.
#include <cstdint>
#include <string>

#include "aa/group.hpp"
#include "scene/bake_object.hpp"

namespace bake {

enum class Verdict { Independent, Dependent, Undecided };
const char* verdict_name(Verdict v);  // "independent", "dependent", "undecided"

struct DirectionAnalysisSettings {
  int symbols = 16;                         // affine symbol budget K
  int initial_grid = 8;                     // tiles per side of texture space to start from
  double min_elevation_deg = 10.0;          // directions closer to a tile's tangent plane are not analysed
  int max_tile_level = 9;                   // finest tile: 1 / (initial_grid * 2^max_tile_level) of texture space
  int max_direction_level = 6;              // finest direction cell: 2^-level of the disk's square along each axis
  std::uint64_t max_area_samples = 400000;  // budget of the proof (all tiles together)
  double max_unproven_fraction = 1e-3;
  int witness_points = 64;       // random surface points of the first witness search
  double footprint = 1.0 / 256;  // ds, dt the shader sees
  int threads = 0;               // 0: all cores
};

struct DirectionAnalysis {
  aa::Group group = aa::Group::View;
  Verdict verdict = Verdict::Undecided;
  std::string reason;               // one line: why
  std::string witness;              // Dependent: where and by how much
  std::uint64_t area_samples = 0;   // affine evaluations of the shader
  std::uint64_t point_samples = 0;  // double evaluations (witness search)
  std::uint64_t proven_leaves = 0;  // (tile, direction cell) leaves proven independent
  std::uint64_t unproven_leaves = 0;
  double unproven_fraction = 0;  // of the analysed (texture area x direction parameters) measure
  bool budget_exhausted = false;
  double seconds = 0;
};

// Throws nothing for shader trouble: non-finite or flagged results simply do not prove anything.
DirectionAnalysis analyse_direction_dependence(const BakeObject& object, aa::Group group,
                                               const DirectionAnalysisSettings& settings);

}  // namespace bake
