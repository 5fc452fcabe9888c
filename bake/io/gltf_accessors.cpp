// The one decoder of glTF accessors (gltf_accessors.hpp), shared by bake's mesh reader and the
// viewer's loader.
#include "io/gltf_accessors.hpp"

#include <algorithm>
#include <cstring>
#include <limits>

namespace io {

namespace tg = tinygltf;

void GltfAccessors::fail(const std::string& what) { throw GltfError(what); }

// One accessor decoded to its components (count x components, doubles: floats exactly), normalised integers mapped
// to [0, 1] or [-1, 1], sparse values substituted. `allowed` lists the component types the
// caller accepts for this use.
std::vector<double> GltfAccessors::components(int accessor_index, int type, std::initializer_list<int> allowed,
                                              const std::string& what) const {
  const tg::Accessor& a = accessor(accessor_index, what);
  if (a.type != type)
    fail(what + ": accessor " + std::to_string(accessor_index) + " has type " + type_name(a.type) + ", expected " +
         type_name(type));
  if (std::find(allowed.begin(), allowed.end(), a.componentType) == allowed.end())
    fail(what + ": accessor " + std::to_string(accessor_index) + " has component type " +
         std::to_string(a.componentType) + ", not allowed here");
  if (a.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT && !a.normalized)
    fail(what + ": accessor " + std::to_string(accessor_index) + " holds integers that are not normalised");
  const int n = tg::GetNumComponentsInType(std::uint32_t(type));
  std::vector<double> out(a.count * std::size_t(n), 0.0);
  auto decode = [&](const unsigned char* src, double* dst) {
    for (int c = 0; c < n; ++c) dst[c] = component(src, a.componentType, c);
  };
  if (a.bufferView >= 0) {
    const Span s = view_span(a.bufferView, a.byteOffset, a.count, element_size(a), what, accessor_index);
    for (std::size_t i = 0; i < a.count; ++i) decode(s.data + i * s.stride, &out[i * n]);
  }
  if (a.sparse.isSparse) {
    const std::vector<std::uint32_t> where = sparse_indices(a, accessor_index, what);
    const int values_view = a.sparse.values.bufferView;
    const Span s = view_span(values_view, std::size_t(std::max(a.sparse.values.byteOffset, 0)), where.size(),
                             element_size(a), what + " (sparse values)", accessor_index, /*tight=*/true);
    for (std::size_t k = 0; k < where.size(); ++k) decode(s.data + k * s.stride, &out[std::size_t(where[k]) * n]);
  }
  return out;
}

// An index accessor (SCALAR u8/u16/u32), sparse-aware; every value checked against
// `vertex_count`.
std::vector<std::uint32_t> GltfAccessors::indices(int accessor_index, std::size_t vertex_count,
                                                  int& component_type) const {
  const std::string what = "indices";
  const tg::Accessor& a = accessor(accessor_index, what);
  if (a.type != TINYGLTF_TYPE_SCALAR)
    fail("indices: accessor " + std::to_string(accessor_index) + " has type " + type_name(a.type) +
         ", expected SCALAR");
  component_type = a.componentType;
  if (a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
      a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
      a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
    fail("indices: accessor " + std::to_string(accessor_index) + " must hold unsigned byte, short or int values");
  std::vector<std::uint32_t> out(a.count, 0);
  if (a.bufferView >= 0) {
    const Span s = view_span(a.bufferView, a.byteOffset, a.count, element_size(a), what, accessor_index);
    for (std::size_t i = 0; i < a.count; ++i) out[i] = unsigned_value(s.data + i * s.stride, a.componentType);
  }
  if (a.sparse.isSparse) {
    const std::vector<std::uint32_t> where = sparse_indices(a, accessor_index, what);
    const Span s = view_span(a.sparse.values.bufferView, std::size_t(std::max(a.sparse.values.byteOffset, 0)),
                             where.size(), element_size(a), "indices (sparse values)", accessor_index, true);
    for (std::size_t k = 0; k < where.size(); ++k)
      out[where[k]] = unsigned_value(s.data + k * s.stride, a.componentType);
  }
  for (std::size_t i = 0; i < out.size(); ++i)
    if (out[i] >= vertex_count)
      fail("indices: accessor " + std::to_string(accessor_index) + " index " + std::to_string(i) + " is " +
           std::to_string(out[i]) + ", out of range for " + std::to_string(vertex_count) + " vertices");
  return out;
}

std::size_t GltfAccessors::count(int accessor_index, const std::string& what) const {
  return accessor(accessor_index, what).count;
}

const tg::Accessor& GltfAccessors::accessor(int index, const std::string& what) const {
  if (index < 0 || std::size_t(index) >= g_.accessors.size())
    fail(what + ": accessor " + std::to_string(index) + " does not exist");
  const tg::Accessor& a = g_.accessors[std::size_t(index)];
  if (tg::GetComponentSizeInBytes(std::uint32_t(a.componentType)) <= 0)
    fail(what + ": accessor " + std::to_string(index) + " has an invalid component type " +
         std::to_string(a.componentType));
  if (tg::GetNumComponentsInType(std::uint32_t(a.type)) <= 0)
    fail(what + ": accessor " + std::to_string(index) + " has an invalid type");
  // The count comes from the file and sizes an allocation before any buffer bounds it (an
  // accessor without a bufferView has none): refuse absurd ones (a crash
  // found while fuzzing).
  if (a.count > (std::size_t{1} << 26))
    fail(what + ": accessor " + std::to_string(index) + " has " + std::to_string(a.count) +
         " elements, more than is loaded");
  // The glTF specification asks every element to start on a multiple of its component size
  // (accessor byteOffset + bufferView byteOffset); a misaligned one points at wrong bytes.
  const std::size_t csize = std::size_t(tg::GetComponentSizeInBytes(std::uint32_t(a.componentType)));
  if (a.bufferView >= 0 && std::size_t(a.bufferView) < g_.bufferViews.size()) {
    const std::size_t start = g_.bufferViews[std::size_t(a.bufferView)].byteOffset + a.byteOffset;
    if (start % csize != 0)
      fail(what + ": accessor " + std::to_string(index) + " starts at byte " + std::to_string(start) +
           " of its buffer, not a multiple of its component size " + std::to_string(csize));
  }
  return a;
}

std::size_t GltfAccessors::element_size(const tg::Accessor& a) {
  return std::size_t(tg::GetComponentSizeInBytes(std::uint32_t(a.componentType))) *
         std::size_t(tg::GetNumComponentsInType(std::uint32_t(a.type)));
}

// The bytes of `count` elements of `elem` bytes at `offset` in a buffer view, bounds-checked
// against the view and the view against its buffer.
GltfAccessors::Span GltfAccessors::view_span(int view_index, std::size_t offset, std::size_t count, std::size_t elem,
                                             const std::string& what, int accessor_index, bool tight) const {
  const std::string acc = "accessor " + std::to_string(accessor_index);
  if (view_index < 0 || std::size_t(view_index) >= g_.bufferViews.size())
    fail(what + ": " + acc + " names buffer view " + std::to_string(view_index) + ", which does not exist");
  const tg::BufferView& v = g_.bufferViews[std::size_t(view_index)];
  if (v.buffer < 0 || std::size_t(v.buffer) >= g_.buffers.size())
    fail(what + ": buffer view " + std::to_string(view_index) + " names a missing buffer");
  const tg::Buffer& b = g_.buffers[std::size_t(v.buffer)];
  if (v.byteOffset > b.data.size() || v.byteLength > b.data.size() - v.byteOffset)
    fail(what + ": buffer view " + std::to_string(view_index) + " (bytes " + std::to_string(v.byteOffset) + ".." +
         std::to_string(v.byteOffset + v.byteLength) + ") runs past the end of buffer " + std::to_string(v.buffer) +
         " (" + std::to_string(b.data.size()) + " bytes): truncated buffer?");
  const std::size_t stride = (tight || v.byteStride == 0) ? elem : v.byteStride;
  if (stride < elem)
    fail(what + ": buffer view " + std::to_string(view_index) + " has byteStride " + std::to_string(stride) +
         ", smaller than one element (" + std::to_string(elem) + ")");
  if (count > 0) {
    const std::size_t last = offset + (count - 1) * stride + elem;  // one past the last byte
    if ((count - 1) > (std::numeric_limits<std::size_t>::max() - offset - elem) / stride || last > v.byteLength)
      fail(what + ": " + acc + " (" + std::to_string(count) + " elements) runs past the end of buffer view " +
           std::to_string(view_index) + " (" + std::to_string(v.byteLength) + " bytes)");
  }
  return {b.data.data() + v.byteOffset + offset, stride};
}

std::vector<std::uint32_t> GltfAccessors::sparse_indices(const tg::Accessor& a, int accessor_index,
                                                         const std::string& what) const {
  const int ct = a.sparse.indices.componentType;
  if (ct != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && ct != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
      ct != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
    fail(what + ": accessor " + std::to_string(accessor_index) + " has sparse indices that are not unsigned integers");
  if (a.sparse.count < 0 || std::size_t(a.sparse.count) > a.count)
    fail(what + ": accessor " + std::to_string(accessor_index) + " has a sparse count of " +
         std::to_string(a.sparse.count) + " for " + std::to_string(a.count) + " elements");
  const Span s = view_span(a.sparse.indices.bufferView, std::size_t(std::max(a.sparse.indices.byteOffset, 0)),
                           std::size_t(a.sparse.count), std::size_t(tg::GetComponentSizeInBytes(std::uint32_t(ct))),
                           what + " (sparse indices)", accessor_index, true);
  std::vector<std::uint32_t> out(std::size_t(a.sparse.count));
  for (std::size_t k = 0; k < out.size(); ++k) {
    out[k] = unsigned_value(s.data + k * s.stride, ct);
    if (out[k] >= a.count)
      fail(what + ": accessor " + std::to_string(accessor_index) + " sparse index " + std::to_string(out[k]) +
           " is out of range for " + std::to_string(a.count) + " elements");
  }
  return out;
}

std::uint32_t GltfAccessors::unsigned_value(const unsigned char* p, int ct) {
  switch (ct) {
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return *p;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      std::uint16_t v;
      std::memcpy(&v, p, 2);
      return v;
    }
    default: {
      std::uint32_t v;
      std::memcpy(&v, p, 4);
      return v;
    }
  }
}

double GltfAccessors::component(const unsigned char* p, int ct, int c) {
  switch (ct) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: {
      float v;
      std::memcpy(&v, p + 4 * c, 4);
      return v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return float(p[c]) / 255.0f;
    case TINYGLTF_COMPONENT_TYPE_BYTE:
      return std::max(float(std::int8_t(p[c])) / 127.0f, -1.0f);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      std::uint16_t v;
      std::memcpy(&v, p + 2 * c, 2);
      return double(v) / 65535.0;
    }
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      std::int16_t v;
      std::memcpy(&v, p + 2 * c, 2);
      return std::max(double(v) / 32767.0, -1.0);
    }
    default:
      return 0.0;  // rejected before decoding
  }
}

std::string GltfAccessors::type_name(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR:
      return "SCALAR";
    case TINYGLTF_TYPE_VEC2:
      return "VEC2";
    case TINYGLTF_TYPE_VEC3:
      return "VEC3";
    case TINYGLTF_TYPE_VEC4:
      return "VEC4";
    case TINYGLTF_TYPE_MAT2:
      return "MAT2";
    case TINYGLTF_TYPE_MAT3:
      return "MAT3";
    case TINYGLTF_TYPE_MAT4:
      return "MAT4";
    default:
      return "unknown";
  }
}

std::vector<std::uint32_t> triangle_list(int mode, const std::vector<std::uint32_t>& ids) {
  if (mode == TINYGLTF_MODE_TRIANGLES) return ids;
  std::vector<std::uint32_t> out;
  for (std::size_t i = 2; i < ids.size(); ++i) {
    if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
      if (i % 2 == 0)
        out.insert(out.end(), {ids[i - 2], ids[i - 1], ids[i]});
      else
        out.insert(out.end(), {ids[i - 1], ids[i - 2], ids[i]});  // keep the winding
    } else {                                                      // fan
      out.insert(out.end(), {ids[0], ids[i - 1], ids[i]});
    }
  }
  return out;
}

}  // namespace io
