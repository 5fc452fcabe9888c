#pragma once
// The chart mask of a surface at a texture resolution: a texel is covered when its closed
// rectangle overlaps one of the surface's pieces (a chart rectangle, a UV triangle), by the
// surface's own exact overlap test.
#include "sample/coverage.hpp"
#include "surface/texture_surface.hpp"

namespace bake {

sample::ChartMask chartMask(const surface::TextureSurface& surface, std::int64_t width, std::int64_t height);

}  // namespace bake
