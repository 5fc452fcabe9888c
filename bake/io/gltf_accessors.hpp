#pragma once
// The one decoder of glTF accessors, for bake's mesh reader (bake/surface/gltf_read.cpp) and the
// viewer's loader (render/gltf_model.cpp): every count, offset, stride and alignment checked
// against its buffer view and buffer without overflow (offsets, strides and counts come from the
// file; the checks were found by fuzzing), sparse accessors substituted, component types checked
// per use, normalised integers mapped to [0, 1] or [-1, 1], indices checked against the vertex
// count, and TRIANGLES, TRIANGLE_STRIP and TRIANGLE_FAN turned into one triangle list. A problem
// is a GltfError ("<what>: accessor N ..."): each loader prefixes its file and rethrows it as its
// own error, so both refuse exactly the same files.
#include <tiny_gltf.h>

#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <vector>

namespace io {

struct GltfError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class GltfAccessors {
 public:
  explicit GltfAccessors(const tinygltf::Model& model) : g_(model) {}

  // The accessor's elements (type TINYGLTF_TYPE_*, component types among `allowed`; integer
  // components must be normalised), count x components values; `what` names the use in errors.
  std::vector<double> components(int accessor_index, int type, std::initializer_list<int> allowed,
                                 const std::string& what) const;
  // An index accessor (SCALAR u8/u16/u32), every value below vertex_count; its component type
  // is returned in component_type.
  std::vector<std::uint32_t> indices(int accessor_index, std::size_t vertex_count, int& component_type) const;
  std::size_t count(int accessor_index, const std::string& what) const;

 private:
  struct Span {
    const unsigned char* data;
    std::size_t stride;
  };
  [[noreturn]] static void fail(const std::string& what);
  const tinygltf::Accessor& accessor(int index, const std::string& what) const;
  static std::size_t element_size(const tinygltf::Accessor& a);
  // The bytes of `count` elements of `elem` bytes at `offset` in a buffer view, bounds-checked
  // against the view and the view against its buffer (tight: ignore the view's stride).
  Span view_span(int view_index, std::size_t offset, std::size_t count, std::size_t elem, const std::string& what,
                 int accessor_index, bool tight = false) const;
  std::vector<std::uint32_t> sparse_indices(const tinygltf::Accessor& a, int accessor_index,
                                            const std::string& what) const;
  static std::uint32_t unsigned_value(const unsigned char* p, int ct);
  static double component(const unsigned char* p, int ct, int c);
  static std::string type_name(int type);

  const tinygltf::Model& g_;
};

// Triangle lists from TRIANGLES, TRIANGLE_STRIP and TRIANGLE_FAN (as vertex ids into the
// primitive's vertex order: indices if present, else 0..n-1). A TRIANGLES list that is not a
// multiple of three is returned as it is: the caller refuses it.
std::vector<std::uint32_t> triangle_list(int mode, const std::vector<std::uint32_t>& ids);

}  // namespace io
