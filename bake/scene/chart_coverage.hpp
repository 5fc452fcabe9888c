#pragma once
// The chart mask of a surface at a texture resolution: a texel is covered when its closed
// rectangle overlaps one of the surface's pieces (a chart rectangle, a UV triangle), by the
// surface's own exact overlap test. Texels that a piece's edge crosses are clipped to the pieces
// (ChartArea): their box-filtered value is the mean over their part on the charts. The mask
// refers to the surface: keep the surface alive while the mask is used.
#include "sample/coverage.hpp"
#include "surface/texture_surface.hpp"

namespace bake {

sample::ChartMask chart_mask(const surface::TextureSurface& surface, std::int64_t width, std::int64_t height);

}  // namespace bake
