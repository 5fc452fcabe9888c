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
#include "io/gltf_accessors.hpp"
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

bool skip_images(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int, void*) {
  return true;  // the mesh is all we need; images are not decoded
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
  // The shared decoder (io/gltf_accessors.hpp): the viewer refuses and accepts the same files.
  const io::GltfAccessors accessors(m);
  std::vector<double> pos, uv, nrm;
  std::vector<uint32_t> tri_ids;
  try {
    pos = accessors.components(pos_it->second, TINYGLTF_TYPE_VEC3, {TINYGLTF_COMPONENT_TYPE_FLOAT}, "POSITION");
    uv = accessors.components(
        uv_it->second, TINYGLTF_TYPE_VEC2,
        {TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT},
        "TEXCOORD_0");
    auto n_it = prim.attributes.find("NORMAL");
    if (n_it != prim.attributes.end())
      nrm = accessors.components(n_it->second, TINYGLTF_TYPE_VEC3, {TINYGLTF_COMPONENT_TYPE_FLOAT}, "NORMAL");
    const size_t nv = pos.size() / 3;
    if (uv.size() / 2 != nv) fail(path, "TEXCOORD_0 and POSITION counts differ");
    if (!nrm.empty() && nrm.size() / 3 != nv) fail(path, "NORMAL and POSITION counts differ");
    std::vector<uint32_t> idx;
    if (prim.indices >= 0) {
      int index_type = 0;
      idx = accessors.indices(prim.indices, nv, index_type);
    } else {
      for (size_t i = 0; i < nv; ++i) idx.push_back(uint32_t(i));
    }
    tri_ids = io::triangle_list(mode, idx);
  } catch (const io::GltfError& e) {
    fail(path, e.what());
  }
  const size_t nv = pos.size() / 3;
  // A NaN or infinity would make the surface (and every bound over it) meaningless.
  auto require_finite = [&](const std::vector<double>& values, const char* name) {
    for (double v : values)
      if (!std::isfinite(v)) fail(path, std::string(name) + ": not a finite number");
  };
  require_finite(pos, "POSITION");
  require_finite(nrm, "NORMAL");
  require_finite(uv, "TEXCOORD_0");
  // A left-over index or two means the file is not what its author meant: say so, do not drop it.
  if (tri_ids.size() % 3 != 0) fail(path, std::to_string(tri_ids.size()) + " vertices do not make whole triangles");
  std::vector<std::array<uint32_t, 3>> tris;
  for (size_t i = 0; i + 2 < tri_ids.size(); i += 3) tris.push_back({tri_ids[i], tri_ids[i + 1], tri_ids[i + 2]});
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

void add_node(const std::string& path, const tinygltf::Model& m, int index, const glm::dmat4& parent, TriangleMesh& out,
              int depth) {
  if (index < 0 || size_t(index) >= m.nodes.size()) fail(path, "bad node index");
  if (depth > 64) fail(path, "node hierarchy too deep (a cycle?)");
  const auto& node = m.nodes[size_t(index)];
  glm::dmat4 world = parent * local_matrix(node);
  if (node.mesh >= 0) {
    if (size_t(node.mesh) >= m.meshes.size()) fail(path, "bad mesh index");
    // A skinned mesh in its bind pose: the node's own transform does not apply (gltf_checks.hpp).
    const glm::dmat4 mesh_world = io::is_skinned_node(m, index) ? glm::dmat4(1.0) : world;
    for (const auto& prim : m.meshes[size_t(node.mesh)].primitives) add_primitive(path, m, prim, mesh_world, out);
  }
  for (int child : node.children) add_node(path, m, child, world, out, depth + 1);
}

}  // namespace

TriangleMesh load_gltf_mesh(const std::string& path) { return load_gltf_mesh(path, nullptr); }

TriangleMesh load_gltf_mesh(const std::string& path, std::vector<std::filesystem::path>* opened,
                            std::vector<std::string>* notes) {
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(skip_images, nullptr);
  // Every buffer and image the file names must stay inside its folder; tinygltf would
  // otherwise open `../`, absolute paths and symlinks out of it (image bytes are read even though
  // they are not decoded here).
  std::optional<io::ConfinedFiles> files;
  try {
    files.emplace(path);
  } catch (const io::ConfinementError& e) {
    fail(path, std::string("cannot resolve its folder: ") + e.what());
  }
  loader.SetFsCallbacks(io::confined_gltf_callbacks(*files));
  tinygltf::Model model;
  std::string err, warn;
  bool glb = path.size() >= 4 && (path.substr(path.size() - 4) == ".glb" || path.substr(path.size() - 4) == ".GLB");
  if (const std::string e = io::check_gltf_sizes(files->file()); !e.empty()) fail(path, e);
  bool ok = glb ? loader.LoadBinaryFromFile(&model, &err, &warn, files->file())
                : loader.LoadASCIIFromFile(&model, &err, &warn, files->file());
  if (opened) *opened = files->opened();
  // A refused image is only a warning to tinygltf: the refusal is an error whether or not it failed.
  if (!files->first_refusal().empty()) fail(path, "refused URI " + files->first_refusal());
  if (!ok) {
    for (auto& c : err)
      if (c == '\n') c = ' ';
    fail(path, "cannot load: " + (err.empty() ? std::string("unknown error") : err));
  }
  // A required extension changes what the data means (compressed or quantised geometry, ...):
  // baking the file without it would bake another surface.
  for (const std::string& ext : model.extensionsRequired)
    fail(path, "requires the glTF extension " + ext + ", which bake does not support");
  const io::GltfReport report = io::check_gltf_document(model);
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
      for (int c : n.children)
        if (c >= 0 && size_t(c) < is_child.size()) is_child[size_t(c)] = true;
    for (size_t i = 0; i < model.nodes.size(); ++i)
      if (!is_child[i]) roots.push_back(int(i));
  }
  for (int r : roots) add_node(path, model, r, glm::dmat4(1.0), out, 0);
  if (out.indices.empty()) fail(path, "no triangles with TEXCOORD_0 in the scene");
  return out;
}

}  // namespace surface
