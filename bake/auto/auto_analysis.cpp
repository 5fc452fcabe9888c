#include "auto/auto_analysis.hpp"

#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <span>
#include <vector>

#include "aa/aa.hpp"
#include "aa/provenance.hpp"
#include "sample/point_sampling.hpp"
#include "shaders/evaluate.hpp"

namespace bake {

namespace {

using aa::Affine;
using shading::Light;
using shading::Vec3;
using surface::PieceId;

constexpr double kPi = 3.14159265358979323846;
// A starting tile is fine enough when its geometric normal turns by at most this fraction of the
// minimum elevation (the rest is slack for the affine forms).
// 0.5 measured best on the teapot and the sphere (0.7 and 0.85 leave more unproven and cost more).
constexpr double kTurnFraction = 0.5;

// Two values of one channel differ beyond what rounding in a shader could explain.
bool differs(double a, double b) {
  if (!std::isfinite(a) || !std::isfinite(b)) return false;  // proves nothing
  return std::abs(a - b) > 1e-9 * (1.0 + std::max(std::abs(a), std::abs(b)));
}

// An orthonormal frame around a unit normal.
struct Frame {
  Vec3<double> n{0, 0, 1}, t{1, 0, 0}, b{0, 1, 0};
};

double length(const Vec3<double>& v) { return std::sqrt(shading::dot(v, v)); }

std::optional<Frame> frame_around(Vec3<double> n) {
  const double len = length(n);
  if (!(len > 1e-300) || !std::isfinite(len)) return std::nullopt;
  n = n / len;
  // The world axis least aligned with n completes the frame.
  Vec3<double> axis(1, 0, 0);
  if (std::abs(n.y) < std::abs(n.x) && std::abs(n.y) <= std::abs(n.z))
    axis = Vec3<double>(0, 1, 0);
  else if (std::abs(n.z) < std::abs(n.x) && std::abs(n.z) < std::abs(n.y))
    axis = Vec3<double>(0, 0, 1);
  Vec3<double> t = shading::cross(n, axis);
  t = t / length(t);
  Frame f;
  f.n = n;
  f.t = t;
  f.b = shading::cross(n, t);
  return f;
}

// The geometric normal of a piece at a point (the shading normal where Ng vanishes).
Vec3<double> normal_at(const surface::TextureSurface& surf, PieceId piece, double s, double t) {
  const surface::Geometry<double> g = surf.geometry(piece, s, t, surface::Derivatives::None);
  if (length(g.Ng) > 1e-300) return g.Ng;
  return shading::value_of(g.N);
}

// Directions: w = n + a t + b b with (a, b) in [-A, A]^2, A = cot(min_elevation): gnomonic
// coordinates on the tile's tangent plane. The disk a^2 + b^2 <= A^2 is exactly the set of
// directions at least min_elevation above the tangent plane, and w . Ng is affine in (a, b), so the
// affine forms see "in front of the surface" without approximation. w is not normalised: every
// shader normalises I and L or uses only their sign (RenderMan's I has any length; a test holds
// the shaders to it).
// Cells are dyadic boxes of the unit square (u_a, u_b), a = A (2 u_a - 1), so a cell's centre and
// half-width are exact and its input symbols are exactly its coordinates. Cells entirely outside
// the disk are outside the domain.
struct Cell {
  double lo[2] = {0, 0}, hi[2] = {1, 1};
  int level[2] = {0, 0};
  double measure() const { return (hi[0] - lo[0]) * (hi[1] - lo[1]); }
  bool outside_disk() const {
    double d2 = 0;
    for (int k = 0; k < 2; ++k) {
      const double a = 2 * lo[k] - 1, b = 2 * hi[k] - 1;  // in units of A
      const double nearest = (a <= 0 && b >= 0) ? 0.0 : std::min(std::abs(a), std::abs(b));
      d2 += nearest * nearest;
    }
    return d2 > 1.0 + 1e-12;
  }
};

template <class S>
Vec3<S> direction_of(const Frame& f, const S& ua, const S& ub, double A) {
  const S a = ua * (2.0 * A) - A;
  const S b = ub * (2.0 * A) - A;
  return f.n + (f.t * a + f.b * b);
}

// A direction of the disk from two uniform numbers (area-uniform over the disk).
Vec3<double> disk_direction(const Frame& f, double x, double y, double A) {
  const double r = A * std::sqrt(x), phi = 2.0 * kPi * y;
  return f.n + f.t * (r * std::cos(phi)) + f.b * (r * std::sin(phi));
}

// An input symbol covering [lo, hi] (bounds clipped to a chart need not be dyadic): the
// half-width is widened by a few ulps so that centre +- half-width contains the range exactly.
Affine input_over(aa::AffineContext& ctx, double lo, double hi, aa::Group g) {
  const double c = 0.5 * lo + 0.5 * hi;
  const double h = 0.5 * (hi - lo) +
                   4.0 * std::numeric_limits<double>::epsilon() * std::max({std::abs(lo), std::abs(hi), std::abs(c)}) +
                   std::numeric_limits<double>::denorm_min();
  return ctx.input(c, h, g);
}

// One unit of work: a tile of texture space on one piece, with a frame, and direction cells for
// the view (always) and the light (light analysis only).
struct Item {
  double s0 = 0, t0 = 0, s1 = 1, t1 = 1;
  int tile_level = 0;
  PieceId piece = 0;
  Frame frame;
  Cell view, light;
  bool hopeless = false;
};

struct TileOutcome {
  std::uint64_t area_samples = 0, point_samples = 0, proven = 0, unproven = 0;
  double measure = 0, unproven_measure = 0;
  bool budget_exhausted = false;
  std::string witness;  // non-empty: a witness found here
};

class Analyser {
 public:
  Analyser(const BakeObject& object, aa::Group group, const DirectionAnalysisSettings& settings)
      : object_(object),
        group_(group),
        mask_(aa::mask_of(group)),
        settings_(settings),
        e_min_(settings.min_elevation_deg * kPi / 180.0),
        A_(1.0 / std::tan(e_min_)),
        light_analysis_(group == aa::Group::Light) {}

  // Point samples of the shader at one point for two sets of directions; the channel values.
  std::optional<std::array<double, 4>> point_value(PieceId piece, double s, double t, const Vec3<double>& view,
                                                   const Vec3<double>& light) const {
    std::vector<Light<double>> lights = lights_for<double>(light);
    shaders::ShadeInput<double> in{s, t, settings_.footprint, settings_.footprint};
    in.view = &view;
    try {
      const shading::Shaded<double> r = shaders::evaluate<double>(
          *object_.material, *object_.surface, piece, std::span<const Light<double>>(lights), object_.eye, in);
      return std::array<double, 4>{r.Ci.r, r.Ci.g, r.Ci.b, r.Oi};
    } catch (const std::exception&) {
      return std::nullopt;
    }
  }

  // A witness at point (s, t) of the piece: the analysed group's direction takes each of
  // `candidates`, the other group's stays at `other`; every direction must face the front of the
  // surface at the point. Returns a description when two results differ.
  std::string witness_at(PieceId piece, double s, double t, std::span<const Vec3<double>> candidates,
                         const Vec3<double>& other, std::uint64_t& point_samples) const {
    const Vec3<double> ng = normal_at(*object_.surface, piece, s, t);
    if (!(length(ng) > 0)) return {};
    auto front = [&](const Vec3<double>& d) { return shading::dot(d, ng) > 1e-9 * length(ng); };
    if (!front(other)) return {};
    std::optional<std::array<double, 4>> first;
    Vec3<double> first_dir;
    for (const Vec3<double>& d : candidates) {
      if (!front(d)) continue;
      const Vec3<double>& view = light_analysis_ ? other : d;
      const Vec3<double>& light = light_analysis_ ? d : other;
      const auto v = point_value(piece, s, t, view, light);
      ++point_samples;
      if (!v) continue;
      if (!first) {
        first = v;
        first_dir = d;
        continue;
      }
      for (int c = 0; c < 4; ++c)
        if (differs((*first)[static_cast<std::size_t>(c)], (*v)[static_cast<std::size_t>(c)])) {
          static const char* names[4] = {"Ci.r", "Ci.g", "Ci.b", "Oi"};
          const Vec3<double> d0 = first_dir / length(first_dir), d1 = d / length(d);  // shown as unit vectors
          char buf[320];
          std::snprintf(
              buf, sizeof buf,
              "at (s, t) = (%.6g, %.6g), %s (%.4f, %.4f, %.4f) gives %s = %.9g, (%.4f, %.4f, %.4f) gives %.9g", s, t,
              light_analysis_ ? "light direction" : "view direction", d0.x, d0.y, d0.z, names[c],
              (*first)[static_cast<std::size_t>(c)], d1.x, d1.y, d1.z, (*v)[static_cast<std::size_t>(c)]);
          return buf;
        }
    }
    return {};
  }

  // The first, cheap search: random points and random front-facing directions.
  std::string random_witness(std::uint64_t& point_samples) const {
    for (int k = 0; k < settings_.witness_points; ++k) {
      const std::uint64_t h = sample::mix_bits(0x5eedULL * 1315423911ULL + static_cast<std::uint64_t>(k));
      const double s = sample::unit_from_bits(sample::mix_bits(h ^ 1)),
                   t = sample::unit_from_bits(sample::mix_bits(h ^ 2));
      const std::optional<PieceId> piece = object_.surface->piece_at(s, t);
      if (!piece) continue;
      const std::optional<Frame> f = frame_around(normal_at(*object_.surface, *piece, s, t));
      if (!f) continue;
      auto random_direction = [&](std::uint64_t salt) {
        return disk_direction(*f, sample::unit_from_bits(sample::mix_bits(h ^ salt)),
                              sample::unit_from_bits(sample::mix_bits(h ^ (salt + 1))), A_);
      };
      std::array<Vec3<double>, 4> candidates;
      for (int j = 0; j < 4; ++j)
        candidates[static_cast<std::size_t>(j)] = random_direction(10 + 2 * static_cast<std::uint64_t>(j));
      const std::string w = witness_at(*piece, s, t, candidates, random_direction(100), point_samples);
      if (!w.empty()) return w;
    }
    return {};
  }

  // The tiles the proof starts from: the initial grid's tiles clipped to each piece's bounds
  // (a piece's formula extends beyond its chart, but only the chart matters), refined where the
  // geometric normal turns by more than kTurnFraction of the minimum elevation inside a tile (a
  // tile's frame would otherwise leave some of its directions behind the surface).
  std::vector<Item> starting_items() const {
    std::vector<Item> items;
    const int n = std::max(1, settings_.initial_grid);
    struct Tile {
      double s0, t0, s1, t1;
      int level;
      PieceId piece;
    };
    std::vector<Tile> stack;
    std::vector<PieceId> pieces;
    for (int j = n - 1; j >= 0; --j)
      for (int i = n - 1; i >= 0; --i) {
        const surface::Rect r{static_cast<double>(i) / n, static_cast<double>(j) / n, static_cast<double>(i + 1) / n,
                              static_cast<double>(j + 1) / n};
        pieces.clear();
        object_.surface->pieces_overlapping(r, pieces);
        for (auto it = pieces.rbegin(); it != pieces.rend(); ++it) {
          const std::optional<surface::Rect> c = clipped(r, *it);
          if (c) stack.push_back({c->s0, c->t0, c->s1, c->t1, 0, *it});
        }
      }
    while (!stack.empty()) {
      const Tile tile = stack.back();
      stack.pop_back();
      const PieceId p = tile.piece;
      const double sc = 0.5 * (tile.s0 + tile.s1), tc = 0.5 * (tile.t0 + tile.t1);
      const std::optional<Frame> f = frame_around(normal_at(*object_.surface, p, sc, tc));
      double turn = kPi;
      if (f) {
        turn = 0;
        for (int a = 0; a <= 2; ++a)
          for (int b = 0; b <= 2; ++b) {
            const double s = tile.s0 + 0.5 * a * (tile.s1 - tile.s0), t = tile.t0 + 0.5 * b * (tile.t1 - tile.t0);
            const Vec3<double> m = normal_at(*object_.surface, p, s, t);
            const double len = length(m);
            const double c = len > 0 ? std::clamp(shading::dot(m, f->n) / len, -1.0, 1.0) : -1.0;
            turn = std::max(turn, std::acos(c));
          }
      }
      if (turn > kTurnFraction * e_min_ && tile.level < settings_.max_tile_level) {
        const double sm = 0.5 * (tile.s0 + tile.s1), tm = 0.5 * (tile.t0 + tile.t1);
        const surface::Rect quads[4] = {{sm, tm, tile.s1, tile.t1},
                                        {tile.s0, tm, sm, tile.t1},
                                        {sm, tile.t0, tile.s1, tm},
                                        {tile.s0, tile.t0, sm, tm}};
        for (const surface::Rect& q : quads)
          if (overlaps_piece(q, p)) stack.push_back({q.s0, q.t0, q.s1, q.t1, tile.level + 1, p});
        continue;
      }
      Item item;
      item.s0 = tile.s0, item.t0 = tile.t0, item.s1 = tile.s1, item.t1 = tile.t1;
      item.tile_level = tile.level;
      item.piece = p;
      if (f) item.frame = *f;
      // Still turning too fast at the finest tile (a singular point of the parametrisation,
      // where Ng vanishes): the proof cannot close here; count it unproven, spend nothing.
      item.hopeless = turn > kTurnFraction * e_min_;
      items.push_back(item);
    }
    return items;
  }

  // r clipped to the bounds of a piece; none when they share no area.
  std::optional<surface::Rect> clipped(const surface::Rect& r, PieceId p) const {
    const surface::Rect b = object_.surface->piece_bounds(p);
    const surface::Rect c{std::max(r.s0, b.s0), std::max(r.t0, b.t0), std::min(r.s1, b.s1), std::min(r.t1, b.t1)};
    if (!(c.s0 < c.s1 && c.t0 < c.t1)) return std::nullopt;
    return c;
  }
  bool overlaps_piece(const surface::Rect& r, PieceId p) const {
    thread_local std::vector<PieceId> pieces;
    pieces.clear();
    object_.surface->pieces_overlapping(r, pieces);
    return std::find(pieces.begin(), pieces.end(), p) != pieces.end();
  }

  // Proves one starting item (and what it splits into) within a budget of area samples.
  TileOutcome prove(const Item& start, std::uint64_t budget) const {
    TileOutcome out;
    // The domain: the tile times the direction disk(s) (pi/4 of the unit square each).
    out.measure = (start.s1 - start.s0) * (start.t1 - start.t0) * (0.25 * kPi) * (light_analysis_ ? 0.25 * kPi : 1.0);
    std::vector<Item> stack{start};
    if (start.hopeless) {
      ++out.unproven;
      out.unproven_measure = out.measure;
      return out;
    }
    while (!stack.empty()) {
      const Item item = stack.back();
      stack.pop_back();
      const double item_measure = (item.s1 - item.s0) * (item.t1 - item.t0) * item.view.measure() *
                                  (light_analysis_ ? item.light.measure() : 1.0);
      if (out.area_samples >= budget) {
        out.budget_exhausted = true;
        ++out.unproven;
        out.unproven_measure += item_measure;
        continue;
      }
      ++out.area_samples;
      const Evaluation e = evaluate(item);
      if (!e.dependent) {
        ++out.proven;
        continue;
      }
      if (e.front_certain) {
        const std::string w = witness_in(item, out.point_samples);
        if (!w.empty()) {
          out.witness = w;
          return out;
        }
      }
      // Split the group that contributes most to the width that kept the proof from closing.
      const aa::GroupWidths& w = e.front_certain ? e.result_widths : e.front_widths;
      struct Option {
        double width;
        int which;  // 0 surface, 1 view, 2 light
      };
      std::vector<Option> options;
      if (item.tile_level < settings_.max_tile_level) options.push_back({w[aa::Group::Surface], 0});
      if (std::min(item.view.level[0], item.view.level[1]) < settings_.max_direction_level)
        options.push_back({w[aa::Group::View], 1});
      if (light_analysis_ && std::min(item.light.level[0], item.light.level[1]) < settings_.max_direction_level)
        options.push_back({w[aa::Group::Light], 2});
      if (options.empty()) {
        ++out.unproven;
        out.unproven_measure += item_measure;
        continue;
      }
      const Option best = *std::max_element(options.begin(), options.end(),
                                            [](const Option& a, const Option& b) { return a.width < b.width; });
      if (best.which == 0) {
        // A finer tile gets its own frame, so its directions start again from the whole domain.
        const double sm = 0.5 * (item.s0 + item.s1), tm = 0.5 * (item.t0 + item.t1);
        const double box[4][4] = {{item.s0, item.t0, sm, tm},
                                  {sm, item.t0, item.s1, tm},
                                  {item.s0, tm, sm, item.t1},
                                  {sm, tm, item.s1, item.t1}};
        for (const auto& b : box) {
          if (!overlaps_piece(surface::Rect{b[0], b[1], b[2], b[3]}, item.piece)) continue;
          Item child;
          child.s0 = b[0], child.t0 = b[1], child.s1 = b[2], child.t1 = b[3];
          child.tile_level = item.tile_level + 1;
          child.piece = item.piece;
          // While the directions are still whole disks, a finer tile takes the frame of its own
          // normal (its leaves then cover the tile times its own disk). Once a disk has been
          // split, the frame stays, so that the cells still tile the disk they came from.
          child.frame = item.frame;
          const bool whole_disks =
              item.view.level[0] + item.view.level[1] + item.light.level[0] + item.light.level[1] == 0;
          if (whole_disks)
            if (const std::optional<Frame> f =
                    frame_around(normal_at(*object_.surface, item.piece, 0.5 * (b[0] + b[2]), 0.5 * (b[1] + b[3]))))
              child.frame = *f;
          child.view = item.view;
          child.light = item.light;
          stack.push_back(child);
        }
      } else {
        const Cell& c = best.which == 1 ? item.view : item.light;
        // Split the cell's coarser axis (elevation first on ties).
        const int axis = c.level[0] <= c.level[1] ? 0 : 1;
        const double mid = 0.5 * (c.lo[axis] + c.hi[axis]);
        for (int half = 1; half >= 0; --half) {
          Item child = item;
          Cell& cc = best.which == 1 ? child.view : child.light;
          if (half == 0)
            cc.hi[axis] = mid;
          else
            cc.lo[axis] = mid;
          ++cc.level[axis];
          if (!cc.outside_disk()) stack.push_back(child);
        }
      }
    }
    return out;
  }

 private:
  struct Evaluation {
    bool dependent = true;
    bool front_certain = false;
    aa::GroupWidths front_widths, result_widths;
  };

  template <class S>
  std::vector<Light<S>> lights_for(const Vec3<S>& light_direction) const {
    if (!light_analysis_) return shading::make_lights<S>(object_.lights);
    // The BRDF fit's light: one distant light of unit intensity arriving from light_direction.
    Light<S> l;
    l.type = shading::LightType::Distant;
    l.color = shading::Color<double>(1.0, 1.0, 1.0);
    l.intensity = 1.0;
    l.direction = -light_direction;
    l.position = Vec3<S>(S(0.0), S(0.0), S(0.0));
    return {l};
  }

  Evaluation evaluate(const Item& item) const {
    Evaluation e;
    try {
      aa::AffineContext ctx(settings_.symbols);
      const Affine s = input_over(ctx, item.s0, item.s1, aa::Group::Surface);
      const Affine t = input_over(ctx, item.t0, item.t1, aa::Group::Surface);
      auto inputs_of = [&](const Cell& c, aa::Group g) {
        const Affine ue = ctx.input(0.5 * (c.lo[0] + c.hi[0]), 0.5 * (c.hi[0] - c.lo[0]), g);
        const Affine up = ctx.input(0.5 * (c.lo[1] + c.hi[1]), 0.5 * (c.hi[1] - c.lo[1]), g);
        return direction_of(item.frame, ue, up, A_);
      };
      const Vec3<Affine> view = inputs_of(item.view, aa::Group::View);
      const Vec3<Affine> light_dir = light_analysis_ ? inputs_of(item.light, aa::Group::Light)
                                                     : Vec3<Affine>(Affine(0.0), Affine(0.0), Affine(1.0));
      const std::vector<Light<Affine>> lights = lights_for<Affine>(light_dir);
      shaders::ShadeInput<Affine> in{s, t, Affine(settings_.footprint), Affine(settings_.footprint)};
      in.view = &view;
      const shading::Shaded<Affine> r = shaders::evaluate<Affine>(
          *object_.material, *object_.surface, item.piece, std::span<const Light<Affine>>(lights), object_.eye, in);
      const std::array<const Affine*, 4> channels{&r.Ci.r, &r.Ci.g, &r.Ci.b, &r.Oi};
      e.dependent = false;
      for (const Affine* c : channels)
        if (aa::depends_on(*c, mask_)) {
          e.dependent = true;
          const aa::GroupWidths w = aa::width_by_group(*c);
          for (int g = 0; g < aa::kGroupCount; ++g)
            e.result_widths.width[static_cast<std::size_t>(g)] += w.width[static_cast<std::size_t>(g)];
        }
      if (!e.dependent) return e;
      // Are all the directions in front of the surface over the tile? If not, the cause may be
      // the side faceforward picks, and a finer tile or cell is what helps.
      const surface::Geometry<Affine> geo = object_.surface->geometry(item.piece, s, t, surface::Derivatives::None);
      const Affine fv = shading::dot(view, geo.Ng);
      e.front_certain = aa::certainly(fv > 0.0);
      e.front_widths = aa::width_by_group(fv);
      if (light_analysis_) {
        const Affine fl = shading::dot(light_dir, geo.Ng);
        e.front_certain = e.front_certain && aa::certainly(fl > 0.0);
        const aa::GroupWidths w = aa::width_by_group(fl);
        for (int g = 0; g < aa::kGroupCount; ++g)
          e.front_widths.width[static_cast<std::size_t>(g)] += w.width[static_cast<std::size_t>(g)];
      }
    } catch (const std::exception&) {
      e.dependent = true;  // proves nothing; split (the witness search decides nothing either)
      e.front_certain = false;
      e.front_widths.width[static_cast<std::size_t>(aa::Group::Surface)] = 1.0;
    }
    return e;
  }

  // A witness inside an item: a few points of the tile on its piece, the analysed group's
  // direction at the cell's corners and centre, the other group's at its cell's centre.
  std::string witness_in(const Item& item, std::uint64_t& point_samples) const {
    const Cell& mine = light_analysis_ ? item.light : item.view;
    const Cell& other = light_analysis_ ? item.view : item.light;
    std::array<Vec3<double>, 5> candidates;
    int k = 0;
    for (int a = 0; a < 2; ++a)
      for (int b = 0; b < 2; ++b)
        candidates[static_cast<std::size_t>(k++)] =
            direction_of(item.frame, a ? mine.hi[0] : mine.lo[0], b ? mine.hi[1] : mine.lo[1], A_);
    candidates[4] = direction_of(item.frame, 0.5 * (mine.lo[0] + mine.hi[0]), 0.5 * (mine.lo[1] + mine.hi[1]), A_);
    const Vec3<double> other_dir = light_analysis_ ? direction_of(item.frame, 0.5 * (other.lo[0] + other.hi[0]),
                                                                  0.5 * (other.lo[1] + other.hi[1]), A_)
                                                   : Vec3<double>(0, 0, 1);
    const double points[3][2] = {{0.5, 0.5}, {0.25, 0.75}, {0.75, 0.25}};
    for (const auto& p : points) {
      const double s = item.s0 + p[0] * (item.s1 - item.s0), t = item.t0 + p[1] * (item.t1 - item.t0);
      const std::optional<PieceId> at = object_.surface->piece_at(s, t);
      if (!at || *at != item.piece) continue;
      const std::string w =
          witness_at(item.piece, s, t, candidates, light_analysis_ ? other_dir : candidates[4], point_samples);
      if (!w.empty()) return w;
    }
    return {};
  }

  const BakeObject& object_;
  aa::Group group_;
  aa::GroupMask mask_;
  DirectionAnalysisSettings settings_;
  double e_min_;
  double A_;  // cot(min_elevation): the radius of the direction disk
  bool light_analysis_;
};

}  // namespace

const char* verdict_name(Verdict v) {
  switch (v) {
    case Verdict::Independent:
      return "independent";
    case Verdict::Dependent:
      return "dependent";
    case Verdict::Undecided:
      return "undecided";
  }
  return "?";
}

DirectionAnalysis analyse_direction_dependence(const BakeObject& object, aa::Group group,
                                               const DirectionAnalysisSettings& settings) {
  const auto start = std::chrono::steady_clock::now();
  DirectionAnalysis result;
  result.group = group;
  const std::string what = group == aa::Group::Light ? "light" : "view";
  auto finish = [&] {
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
  };
  const Analyser analyser(object, group, settings);

  // 1. A witness at random points settles most shaders at once.
  const std::string w = analyser.random_witness(result.point_samples);
  if (!w.empty()) {
    result.verdict = Verdict::Dependent;
    result.witness = w;
    result.reason = what + "-dependent: point samples differ " + w;
    return finish();
  }

  // 2. The proof over tiles x direction cells (parallel over the starting tiles; each tile's work
  //    and budget depend only on the tile, so the outcome does not depend on the thread count).
  const std::vector<Item> items = analyser.starting_items();
  std::vector<TileOutcome> outcomes(items.size());
  const std::uint64_t per_item =
      std::max<std::uint64_t>(64, settings.max_area_samples / std::max<std::size_t>(1, items.size()));
  auto run = [&] {
    tbb::parallel_for(std::size_t{0}, items.size(),
                      [&](std::size_t k) { outcomes[k] = analyser.prove(items[k], per_item); });
  };
  if (settings.threads > 0) {
    tbb::task_arena arena(settings.threads);
    arena.execute(run);
  } else {
    run();
  }
  double measure = 0, unproven = 0;
  for (const TileOutcome& o : outcomes) {
    result.area_samples += o.area_samples;
    result.point_samples += o.point_samples;
    result.proven_leaves += o.proven;
    result.unproven_leaves += o.unproven;
    result.budget_exhausted = result.budget_exhausted || o.budget_exhausted;
    measure += o.measure;
    unproven += o.unproven_measure;
    if (result.witness.empty() && !o.witness.empty()) result.witness = o.witness;
  }
  result.unproven_fraction = measure > 0 ? unproven / measure : 0.0;
  char buf[400];
  if (!result.witness.empty()) {
    result.verdict = Verdict::Dependent;
    result.reason = what + "-dependent: point samples differ " + result.witness;
  } else if (items.empty()) {
    result.verdict = Verdict::Independent;
    result.reason = "the surface has no charts: nothing depends on the " + what;
  } else if (result.unproven_fraction <= settings.max_unproven_fraction) {
    result.verdict = Verdict::Independent;
    std::snprintf(
        buf, sizeof buf,
        "%s-independent: proved by provenance (%llu affine samples over %zu tiles x %s directions at least "
        "%g deg above each tile's tangent plane: no result depends on the %s inputs)%s",
        what.c_str(), static_cast<unsigned long long>(result.area_samples), items.size(),
        group == aa::Group::Light ? "light and view" : "view", settings.min_elevation_deg,
        group == aa::Group::Light ? "Light" : "View",
        result.unproven_leaves == 0 ? "" : "; an unproven remainder below the allowed fraction, see unproven_fraction");
    result.reason = buf;
  } else {
    result.verdict = Verdict::Undecided;
    std::snprintf(buf, sizeof buf,
                  "undecided: no witness of %s dependence, but %.3g%% of the domain is not proven (%s)", what.c_str(),
                  100.0 * result.unproven_fraction,
                  result.budget_exhausted ? "the analysis budget ran out" : "finest tiles and cells reached");
    result.reason = buf;
  }
  return finish();
}

}  // namespace bake
