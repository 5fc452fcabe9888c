// Loading glTF meshes through tinygltf (Debian's shared library, which has the implementation).
#include <algorithm>
#include <cmath>
#include <cstring>
#include <optional>
#include <stdexcept>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <tiny_gltf.h>

#include "io/confined_gltf.hpp"
#include "io/gltf_checks.hpp"
#include "surface/gltf_io.hpp"

namespace surface {

namespace {

// Every error is one line: line breaks from tinygltf's messages, or inside a name the file gives
// (a URI may hold an escaped newline), become spaces, as in the viewer's LoadError.
[[noreturn]] void fail(const std::string& path, const std::string& what) {
  std::string message = "glTF '" + path + "': " + what;
  for (char& c : message)
    if (c == '\n' || c == '\r') c = ' ';
  throw std::runtime_error(message);
}

bool skip_images(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int,
                 void*) {
  return true;  // the mesh is all we need; images are not decoded
}

double read_component(const unsigned char* p, int type, bool normalized) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: { float f; std::memcpy(&f, p, 4); return f; }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: { double v = *p; return normalized ? v / 255.0 : v; }
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      double v = double(int8_t(*p));
      return normalized ? std::max(v / 127.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      uint16_t u; std::memcpy(&u, p, 2); return normalized ? u / 65535.0 : u;
    }
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      int16_t s; std::memcpy(&s, p, 2); return normalized ? std::max(s / 32767.0, -1.0) : s;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: { uint32_t u; std::memcpy(&u, p, 4); return u; }
    default: return std::nan("");
  }
}

// Reads `count` elements of `ncomp` components from a buffer view region (any component type).
void read_view(const std::string& path, const tinygltf::Model& m, int view_index, size_t offset, int ctype,
               int ncomp, bool normalized, size_t count, int stride_hint, std::vector<double>& out,
               size_t out_first) {
  if (view_index < 0 || size_t(view_index) >= m.bufferViews.size()) fail(path, "accessor without a valid bufferView");
  const auto& view = m.bufferViews[size_t(view_index)];
  if (view.buffer < 0 || size_t(view.buffer) >= m.buffers.size()) fail(path, "bufferView without a valid buffer");
  const auto& buf = m.buffers[size_t(view.buffer)].data;
  int csize = tinygltf::GetComponentSizeInBytes(uint32_t(ctype));
  if (csize <= 0) fail(path, "unknown component type");
  size_t stride = view.byteStride ? view.byteStride : size_t(stride_hint > 0 ? stride_hint : csize * ncomp);
  const size_t element = size_t(csize * ncomp);
  // Checked without overflow: offsets, strides and counts come from the file (found by fuzzing).
  if (view.byteOffset > buf.size() || offset > buf.size() - view.byteOffset)
    fail(path, "accessor starts past the end of its buffer");
  size_t base = view.byteOffset + offset;
  const size_t available = buf.size() - base;
  if (count > 0 && (element > available || (count - 1) > (available - element) / std::max<size_t>(stride, 1)))
    fail(path, "accessor reads past the end of its buffer");
  for (size_t i = 0; i < count; ++i)
    for (int c = 0; c < ncomp; ++c)
      out[(out_first + i) * size_t(ncomp) + size_t(c)] =
          read_component(buf.data() + base + stride * i + size_t(c * csize), ctype, normalized);
}

std::vector<double> read_accessor(const std::string& path, const tinygltf::Model& m, int index, int want_comp) {
  if (index < 0 || size_t(index) >= m.accessors.size()) fail(path, "bad accessor index");
  const auto& acc = m.accessors[size_t(index)];
  int ncomp = tinygltf::GetNumComponentsInType(uint32_t(acc.type));
  if (ncomp != want_comp) fail(path, "accessor has " + std::to_string(ncomp) + " components, expected " +
                                         std::to_string(want_comp));
  // Counts come from the file: refuse absurd ones before allocating (an accessor without a
  // bufferView, all zeros, has no buffer to bound it; a crash found while fuzzing).
  constexpr size_t kMaxElements = size_t{1} << 26;
  if (acc.count > kMaxElements || (acc.sparse.isSparse && size_t(acc.sparse.count) > acc.count))
    fail(path, "accessor count " + std::to_string(acc.count) + " too large");
  // The glTF specification asks every element to start on a multiple of its component size
  // (accessor byteOffset + bufferView byteOffset); a misaligned one points at wrong bytes.
  const size_t csize = size_t(std::max(tinygltf::GetComponentSizeInBytes(uint32_t(acc.componentType)), 1));
  if (acc.bufferView >= 0 && size_t(acc.bufferView) < m.bufferViews.size()) {
    const size_t start = m.bufferViews[size_t(acc.bufferView)].byteOffset + acc.byteOffset;
    if (start % csize != 0)
      fail(path, "accessor " + std::to_string(index) + " starts at byte " + std::to_string(start) +
                     " of its buffer, not a multiple of its component size " + std::to_string(csize));
  }
  std::vector<double> out(acc.count * size_t(ncomp), 0.0);
  if (acc.bufferView >= 0)
    read_view(path, m, acc.bufferView, acc.byteOffset, acc.componentType, ncomp, acc.normalized, acc.count, 0,
              out, 0);
  if (acc.sparse.isSparse) {
    size_t n = size_t(acc.sparse.count);
    std::vector<double> idx(n), vals(n * size_t(ncomp));
    read_view(path, m, acc.sparse.indices.bufferView, size_t(acc.sparse.indices.byteOffset),
              acc.sparse.indices.componentType, 1, false, n, 0, idx, 0);
    read_view(path, m, acc.sparse.values.bufferView, size_t(acc.sparse.values.byteOffset), acc.componentType, ncomp,
              acc.normalized, n, 0, vals, 0);
    for (size_t i = 0; i < n; ++i) {
      size_t k = size_t(idx[i]);
      if (k >= acc.count) fail(path, "sparse index out of range");
      for (int c = 0; c < ncomp; ++c) out[k * size_t(ncomp) + size_t(c)] = vals[i * size_t(ncomp) + size_t(c)];
    }
  }
  return out;
}

glm::dmat4 local_matrix(const tinygltf::Node& n) {
  if (n.matrix.size() == 16) return glm::make_mat4(n.matrix.data());  // column-major, as glTF
  glm::dmat4 T(1.0), R(1.0), S(1.0);
  if (n.translation.size() == 3) T[3] = glm::dvec4(n.translation[0], n.translation[1], n.translation[2], 1.0);
  if (n.rotation.size() == 4)
    R = glm::mat4_cast(glm::dquat(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]));
  if (n.scale.size() == 3) {
    S[0][0] = n.scale[0];
    S[1][1] = n.scale[1];
    S[2][2] = n.scale[2];
  }
  return T * R * S;
}

void add_primitive(const std::string& path, const tinygltf::Model& m, const tinygltf::Primitive& prim,
                   const glm::dmat4& world, TriangleMesh& out) {
  int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
  if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP && mode != TINYGLTF_MODE_TRIANGLE_FAN)
    return;  // points and lines have no area to bake
  auto pos_it = prim.attributes.find("POSITION");
  if (pos_it == prim.attributes.end()) fail(path, "primitive without POSITION");
  auto uv_it = prim.attributes.find("TEXCOORD_0");
  if (uv_it == prim.attributes.end()) fail(path, "primitive without TEXCOORD_0 cannot be baked in UV space");
  std::vector<double> pos = read_accessor(path, m, pos_it->second, 3);
  std::vector<double> uv = read_accessor(path, m, uv_it->second, 2);
  size_t nv = pos.size() / 3;
  if (uv.size() / 2 != nv) fail(path, "TEXCOORD_0 and POSITION counts differ");
  std::vector<double> nrm;
  auto n_it = prim.attributes.find("NORMAL");
  if (n_it != prim.attributes.end()) {
    nrm = read_accessor(path, m, n_it->second, 3);
    if (nrm.size() / 3 != nv) fail(path, "NORMAL and POSITION counts differ");
  }
  // A NaN or infinity would make the surface (and every bound over it) meaningless.
  auto require_finite = [&](const std::vector<double>& values, const char* name) {
    for (double v : values)
      if (!std::isfinite(v)) fail(path, std::string(name) + ": not a finite number");
  };
  require_finite(pos, "POSITION");
  require_finite(nrm, "NORMAL");
  require_finite(uv, "TEXCOORD_0");
  std::vector<uint32_t> idx;
  if (prim.indices >= 0) {
    const auto& acc = m.accessors.at(size_t(prim.indices));
    if (acc.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
        acc.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
        acc.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
      fail(path, "indices must be unsigned integers");
    for (double d : read_accessor(path, m, prim.indices, 1)) {
      if (d >= double(nv)) fail(path, "index out of range");
      idx.push_back(uint32_t(d));
    }
  } else {
    for (size_t i = 0; i < nv; ++i) idx.push_back(uint32_t(i));
  }
  // A left-over index or two means the file is not what its author meant: say so, do not drop it.
  if (mode == TINYGLTF_MODE_TRIANGLES && idx.size() % 3 != 0)
    fail(path, std::to_string(idx.size()) + " vertices do not make whole triangles");
  std::vector<std::array<uint32_t, 3>> tris;
  if (mode == TINYGLTF_MODE_TRIANGLES) {
    for (size_t i = 0; i + 2 < idx.size(); i += 3) tris.push_back({idx[i], idx[i + 1], idx[i + 2]});
  } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
    for (size_t i = 0; i + 2 < idx.size(); ++i)
      tris.push_back(i % 2 == 0 ? std::array{idx[i], idx[i + 1], idx[i + 2]} : std::array{idx[i + 1], idx[i], idx[i + 2]});
  } else {
    for (size_t i = 1; i + 1 < idx.size(); ++i) tris.push_back({idx[0], idx[i], idx[i + 1]});
  }
  glm::dmat3 normal_matrix = glm::transpose(glm::inverse(glm::dmat3(world)));
  bool mirrored = glm::determinant(glm::dmat3(world)) < 0;
  auto xf_point = [&](size_t i) {
    glm::dvec4 p = world * glm::dvec4(pos[3 * i], pos[3 * i + 1], pos[3 * i + 2], 1.0);
    return Vec3<double>(p.x, p.y, p.z);
  };
  auto unit = [](glm::dvec3 v) {
    double l = glm::length(v);
    return l > 0 ? Vec3<double>(v.x / l, v.y / l, v.z / l) : Vec3<double>(0.0, 1.0, 0.0);
  };
  if (!nrm.empty()) {
    uint32_t base = uint32_t(out.positions.size());
    for (size_t i = 0; i < nv; ++i) {
      out.positions.push_back(xf_point(i));
      out.normals.push_back(unit(normal_matrix * glm::dvec3(nrm[3 * i], nrm[3 * i + 1], nrm[3 * i + 2])));
      out.texcoords.push_back({uv[2 * i], uv[2 * i + 1]});
    }
    for (auto t : tris) {
      if (mirrored) std::swap(t[1], t[2]);  // keep counter-clockwise = front after a mirror
      out.indices.insert(out.indices.end(), {base + t[0], base + t[1], base + t[2]});
    }
  } else {
    // Flat normals: each triangle gets its own corners.
    for (auto t : tris) {
      if (mirrored) std::swap(t[1], t[2]);
      Vec3<double> p[3] = {xf_point(t[0]), xf_point(t[1]), xf_point(t[2])};
      Vec3<double> f = shading::cross(p[1] - p[0], p[2] - p[0]);
      Vec3<double> n = unit(glm::dvec3(f.x, f.y, f.z));
      uint32_t base = uint32_t(out.positions.size());
      for (int k = 0; k < 3; ++k) {
        out.positions.push_back(p[k]);
        out.normals.push_back(n);
        out.texcoords.push_back({uv[2 * t[k]], uv[2 * t[k] + 1]});
      }
      out.indices.insert(out.indices.end(), {base, base + 1, base + 2});
    }
  }
}

void add_node(const std::string& path, const tinygltf::Model& m, int index, const glm::dmat4& parent,
              TriangleMesh& out, int depth) {
  if (index < 0 || size_t(index) >= m.nodes.size()) fail(path, "bad node index");
  if (depth > 64) fail(path, "node hierarchy too deep (a cycle?)");
  const auto& node = m.nodes[size_t(index)];
  glm::dmat4 world = parent * local_matrix(node);
  if (node.mesh >= 0) {
    if (size_t(node.mesh) >= m.meshes.size()) fail(path, "bad mesh index");
    // A skinned mesh in its bind pose: the node's own transform does not apply (gltf_checks.hpp).
    const glm::dmat4 mesh_world = bake::io::is_skinned_node(m, index) ? glm::dmat4(1.0) : world;
    for (const auto& prim : m.meshes[size_t(node.mesh)].primitives) add_primitive(path, m, prim, mesh_world, out);
  }
  for (int child : node.children) add_node(path, m, child, world, out, depth + 1);
}

}  // namespace

TriangleMesh load_gltf_mesh(const std::string& path) {
  return load_gltf_mesh(path, nullptr);
}

TriangleMesh load_gltf_mesh(const std::string& path, std::vector<std::filesystem::path>* opened,
                            std::vector<std::string>* notes) {
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(skip_images, nullptr);
  // Every buffer and image the file names must stay inside its folder; tinygltf would
  // otherwise open `../`, absolute paths and symlinks out of it (image bytes are read even though
  // they are not decoded here).
  std::optional<bake::io::ConfinedFiles> files;
  try {
    files.emplace(path);
  } catch (const bake::io::ConfinementError& e) {
    fail(path, std::string("cannot resolve its folder: ") + e.what());
  }
  loader.SetFsCallbacks(bake::io::confined_gltf_callbacks(*files));
  tinygltf::Model model;
  std::string err, warn;
  bool glb = path.size() >= 4 && (path.substr(path.size() - 4) == ".glb" || path.substr(path.size() - 4) == ".GLB");
  if (const std::string e = bake::io::check_gltf_sizes(files->file()); !e.empty()) fail(path, e);
  bool ok = glb ? loader.LoadBinaryFromFile(&model, &err, &warn, files->file())
                : loader.LoadASCIIFromFile(&model, &err, &warn, files->file());
  if (opened) *opened = files->opened();
  // A refused image is only a warning to tinygltf: the refusal is an error whether or not it failed.
  if (!files->first_refusal().empty()) fail(path, "refused URI " + files->first_refusal());
  if (!ok) {
    for (auto& c : err) if (c == '\n') c = ' ';
    fail(path, "cannot load: " + (err.empty() ? std::string("unknown error") : err));
  }
  // A required extension changes what the data means (compressed or quantised geometry, ...):
  // baking the file without it would bake another surface.
  for (const std::string& ext : model.extensionsRequired)
    fail(path, "requires the glTF extension " + ext + ", which bake does not support");
  const bake::io::GltfReport report = bake::io::check_gltf_document(model);
  if (!report.error.empty()) fail(path, report.error);
  if (notes) *notes = report.notes;
  TriangleMesh out;
  std::vector<int> roots;
  if (model.defaultScene >= 0 && size_t(model.defaultScene) < model.scenes.size()) {
    roots = model.scenes[size_t(model.defaultScene)].nodes;
  } else if (!model.scenes.empty()) {
    roots = model.scenes[0].nodes;
  } else {
    std::vector<bool> is_child(model.nodes.size(), false);
    for (const auto& n : model.nodes)
      for (int c : n.children) if (c >= 0 && size_t(c) < is_child.size()) is_child[size_t(c)] = true;
    for (size_t i = 0; i < model.nodes.size(); ++i) if (!is_child[i]) roots.push_back(int(i));
  }
  for (int r : roots) add_node(path, model, r, glm::dmat4(1.0), out, 0);
  if (out.indices.empty()) fail(path, "no triangles with TEXCOORD_0 in the scene");
  return out;
}

}  // namespace surface
