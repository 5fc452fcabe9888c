// The CPU reference renderer of the image tests: a ray cast of the mesh (all hits, sorted), with
// the same camera (render/camera.hpp), the same texture and mip chain (render::build_mip_chain),
// bilinear/trilinear filtering with the level of detail from screen-space derivatives, the
// standard multisample positions (shading at the pixel centre, as multisampling does), and exact
// front-to-back compositing of every layer. Independent of the GPU code path.
#pragma once

#include "render/camera.hpp"
#include "render/gltf_model.hpp"
#include "render/image.hpp"

#include <glm/glm.hpp>

#include <vector>

namespace reftest {

struct RefTriangle {
  glm::dvec3 p[3];
  glm::dvec2 uv[3];
  bool double_sided = false;
};

struct Hit {
  double t = 0.0;
  std::size_t triangle = 0;
  bool front = true;
};

// All intersections of a ray with a triangle set, through a bounding volume hierarchy.
class RayCaster {
 public:
  explicit RayCaster(std::vector<RefTriangle> triangles);
  // Every hit in front of the origin, nearest first; back faces of single-sided triangles are
  // skipped, and a ray through a shared edge counts once.
  std::vector<Hit> hits(const render::Ray& ray) const;
  const RefTriangle& triangle(std::size_t i) const { return tris_[i]; }
  std::size_t size() const { return tris_.size(); }

 private:
  struct Node {
    glm::dvec3 lo, hi;
    std::size_t first = 0, count = 0;  // leaf: tris in order_[first, first + count)
    std::size_t left = 0, right = 0;   // inner node children
  };
  std::size_t build(std::size_t first, std::size_t count);
  std::vector<RefTriangle> tris_;
  std::vector<std::size_t> order_;
  std::vector<Node> nodes_;
};

// A texture with its mip chain, sampled like Vulkan with linear filters: texel centres at
// ((i + 0.5) / W, (j + 0.5) / H), t = 0 at the top row.
struct RefTexture {
  std::vector<render::Image> levels;  // RGBA
  render::Wrap wrap_s = render::Wrap::Repeat;
  render::Wrap wrap_t = render::Wrap::Repeat;

  glm::dvec4 bilinear(std::size_t level, glm::dvec2 uv) const;
  glm::dvec4 trilinear(glm::dvec2 uv, double lod) const;
};

struct ReferenceOptions {
  int width = 256;
  int height = 256;
  render::OrbitCamera camera;
  glm::dvec4 background{0.0, 0.0, 0.0, 1.0};  // linear RGB, straight alpha
  int samples = 1;                            // 1 (pixel centre) or 4 (Vulkan standard positions)
  // Translucent objects split fragments at alpha ~0 / ~1 and blend the rest; others are cut out
  // at 0.5 (as the renderer's texture mode does).
  bool translucent = false;
};

// Linear, premultiplied RGBA.
render::Image render_reference(const RayCaster& scene, const RefTexture& texture, const ReferenceOptions& options);

// As the viewer writes PNGs: straight alpha, sRGB-encoded, 8 bits.
std::vector<std::uint8_t> encode_like_viewer(const render::Image& premultiplied);

}  // namespace reftest
