// A glTF 2.0 file read into plain CPU arrays, ready for upload: node hierarchy flattened into mesh
// instances with world matrices; every accessor decoded (normalised integers, byte strides,
// sparse substitution) and checked against its buffer; indices checked against the vertex count;
// missing normals computed (flat, as the glTF specification asks). No Vulkan here.
#pragma once

#include "render/image.hpp"

#include <glm/glm.hpp>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace render {

struct Bounds {
  glm::dvec3 min{std::numeric_limits<double>::infinity()};
  glm::dvec3 max{-std::numeric_limits<double>::infinity()};

  bool empty() const { return min.x > max.x; }
  void add(const glm::dvec3& p) {
    min = glm::min(min, p);
    max = glm::max(max, p);
  }
  void add(const Bounds& b) {
    if (!b.empty()) add(b.min), add(b.max);
  }
  glm::dvec3 centre() const { return 0.5 * (min + max); }
  double radius() const { return 0.5 * glm::length(max - min); }
};

struct Vertex {
  glm::vec3 position;
  glm::vec3 normal;
  glm::vec2 uv;  // TEXCOORD_0 (or the set the material's base colour texture names)
};

enum class AlphaMode { Opaque, Mask, Blend };
enum class Filter { Nearest, Linear };
enum class MipFilter { None, Nearest, Linear };
enum class Wrap { Repeat, ClampToEdge, MirroredRepeat };

struct Sampler {
  Filter mag = Filter::Linear;
  Filter min = Filter::Linear;
  MipFilter mip = MipFilter::Linear;
  Wrap wrap_s = Wrap::Repeat;
  Wrap wrap_t = Wrap::Repeat;
};

struct Texture {
  int image = -1;  // index into Model::images
  Sampler sampler;
};

// A glTF material as the viewer shows it (the bake's shaders::Material is a bound shader).
struct GltfMaterial {
  std::string name;
  glm::vec4 base_color_factor{1.0f};
  int base_color_texture = -1;  // index into Model::textures
  int base_color_texcoord = 0;
  AlphaMode alpha_mode = AlphaMode::Opaque;
  float alpha_cutoff = 0.5f;
  bool double_sided = false;
};

enum class IndexWidth { None, U16, U32 };

struct Primitive {
  std::vector<Vertex> vertices;
  std::vector<std::uint32_t> indices;         // empty for non-indexed draws
  IndexWidth index_width = IndexWidth::None;  // what to upload: u8 and u16 both become U16
  int material = -1;                          // -1: the glTF default material
  bool normals_computed = false;

  std::size_t triangle_count() const {
    return (index_width == IndexWidth::None ? vertices.size() : indices.size()) / 3;
  }
};

struct Mesh {
  std::string name;
  std::vector<Primitive> primitives;
};

struct MeshInstance {
  int mesh = -1;
  glm::dmat4 world{1.0};
};

struct Model {
  std::filesystem::path source;
  std::vector<Mesh> meshes;
  std::vector<MeshInstance> instances;
  std::vector<GltfMaterial> materials;
  std::vector<Texture> textures;
  std::vector<Image> images;          // RGBA, values as stored (colour textures are sRGB-encoded)
  Bounds bounds;                      // world space, over all instances
  std::vector<std::string> warnings;  // things skipped (points, lines, ...), one line each

  // The material a primitive uses (the glTF default material for -1).
  const GltfMaterial& material(int index) const;
};

// Loads a .gltf or .glb file. Throws LoadError (one line, naming the file) for a missing file,
// malformed JSON, a URI outside the file's folder, bad accessors, truncated buffers, out-of-range
// indices, missing textures, or a file with nothing to draw.
Model load_gltf(const std::filesystem::path& path);
// The same, also listing every file it opened (canonical paths), for tests of the confinement:
// a buffer or image URI must resolve inside the folder of `path` (`..`, percent-encoding,
// absolute paths and symlinks out of it are a LoadError naming the URI and the folder).
Model load_gltf(const std::filesystem::path& path, std::vector<std::filesystem::path>* opened);

}  // namespace render
