#include "test_meshes.hpp"

#include <cmath>
#include <cstring>
#include <numbers>
#include <stdexcept>
#include <string>

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <tiny_gltf.h>

namespace lightfield::test {

namespace {

// Images are not needed for ray casting: accept them without decoding.
bool skip_image(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int, void*) {
  return true;
}

double read_component(const unsigned char* p, int type, bool normalized) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: {
      float f;
      std::memcpy(&f, p, 4);
      return f;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return normalized ? *p / 255.0 : *p;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      std::uint16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? v / 65535.0 : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
      std::uint32_t v;
      std::memcpy(&v, p, 4);
      return v;
    }
    default:
      throw std::runtime_error("unsupported accessor component type " + std::to_string(type));
  }
}

// Elements of an accessor as doubles, `components` per element, sparse substitution applied.
std::vector<double> read_accessor(const tinygltf::Model& model, int index) {
  const tinygltf::Accessor& a = model.accessors.at(index);
  const int components = tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(a.type));
  const int size = tinygltf::GetComponentSizeInBytes(static_cast<std::uint32_t>(a.componentType));
  if (components <= 0 || size <= 0) throw std::runtime_error("bad accessor type");
  std::vector<double> out(a.count * components, 0.0);
  if (a.bufferView >= 0) {
    const tinygltf::BufferView& view = model.bufferViews.at(a.bufferView);
    const tinygltf::Buffer& buffer = model.buffers.at(view.buffer);
    const int stride = a.ByteStride(view);
    if (stride <= 0) throw std::runtime_error("bad byte stride");
    const std::size_t begin = view.byteOffset + a.byteOffset;
    if (a.count > 0 && begin + (a.count - 1) * stride + components * size > buffer.data.size())
      throw std::runtime_error("accessor runs past its buffer");
    for (std::size_t e = 0; e < a.count; ++e)
      for (int c = 0; c < components; ++c)
        out[e * components + c] =
            read_component(&buffer.data[begin + e * stride + c * size], a.componentType, a.normalized);
  }
  if (a.sparse.isSparse) {
    const auto& sp = a.sparse;
    const tinygltf::BufferView& iview = model.bufferViews.at(sp.indices.bufferView);
    const tinygltf::BufferView& vview = model.bufferViews.at(sp.values.bufferView);
    const auto& ibuf = model.buffers.at(iview.buffer).data;
    const auto& vbuf = model.buffers.at(vview.buffer).data;
    const int isize = tinygltf::GetComponentSizeInBytes(static_cast<std::uint32_t>(sp.indices.componentType));
    for (int s = 0; s < sp.count; ++s) {
      const auto target = static_cast<std::size_t>(
          read_component(&ibuf.at(iview.byteOffset + sp.indices.byteOffset + std::size_t(s) * isize),
                         sp.indices.componentType, false));
      if (target >= a.count) throw std::runtime_error("sparse index out of range");
      for (int c = 0; c < components; ++c)
        out[target * components + c] =
            read_component(&vbuf.at(vview.byteOffset + sp.values.byteOffset + (std::size_t(s) * components + c) * size),
                           a.componentType, a.normalized);
    }
  }
  return out;
}

glm::dmat4 local_transform(const tinygltf::Node& node) {
  if (node.matrix.size() == 16) return glm::make_mat4(node.matrix.data());  // column-major, as glTF
  glm::dmat4 m(1.0);
  if (node.translation.size() == 3)
    m = glm::translate(m, glm::dvec3(node.translation[0], node.translation[1], node.translation[2]));
  if (node.rotation.size() == 4)
    m = m * glm::mat4_cast(glm::dquat(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]));
  if (node.scale.size() == 3) m = glm::scale(m, glm::dvec3(node.scale[0], node.scale[1], node.scale[2]));
  return m;
}

void add_node(const tinygltf::Model& model, int node_index, const glm::dmat4& parent, TriangleMesh& mesh, int depth) {
  if (depth > 64) throw std::runtime_error("node hierarchy too deep (a cycle?)");
  const tinygltf::Node& node = model.nodes.at(node_index);
  const glm::dmat4 world = parent * local_transform(node);
  if (node.mesh >= 0) {
    const glm::dmat3 normal_matrix = glm::inverseTranspose(glm::dmat3(world));
    for (const tinygltf::Primitive& prim : model.meshes.at(node.mesh).primitives) {
      if (prim.mode != TINYGLTF_MODE_TRIANGLES && prim.mode != -1) continue;
      const auto pos_it = prim.attributes.find("POSITION");
      if (pos_it == prim.attributes.end()) throw std::runtime_error("primitive without POSITION");
      const std::vector<double> pos = read_accessor(model, pos_it->second);
      const std::size_t count = pos.size() / 3;
      std::vector<double> nrm, uv;
      if (auto it = prim.attributes.find("NORMAL"); it != prim.attributes.end()) nrm = read_accessor(model, it->second);
      if (auto it = prim.attributes.find("TEXCOORD_0"); it != prim.attributes.end())
        uv = read_accessor(model, it->second);
      // Either every primitive has normals (texcoords) or the mesh has none.
      const bool first = mesh.positions.empty();
      const bool with_normals = !nrm.empty() && (first || !mesh.normals.empty());
      const bool with_uv = !uv.empty() && (first || !mesh.texcoords.empty());
      if (!with_normals) mesh.normals.clear();
      if (!with_uv) mesh.texcoords.clear();
      const auto base = static_cast<std::uint32_t>(mesh.positions.size());
      for (std::size_t v = 0; v < count; ++v) {
        const glm::dvec4 p = world * glm::dvec4(pos[3 * v], pos[3 * v + 1], pos[3 * v + 2], 1.0);
        mesh.positions.emplace_back(p);
        if (with_normals)
          mesh.normals.emplace_back(
              glm::normalize(normal_matrix * glm::dvec3(nrm[3 * v], nrm[3 * v + 1], nrm[3 * v + 2])));
        if (with_uv) mesh.texcoords.emplace_back(uv[2 * v], uv[2 * v + 1]);
      }
      if (prim.indices >= 0) {
        for (double i : read_accessor(model, prim.indices)) {
          if (i >= double(count)) throw std::runtime_error("index out of range");
          mesh.indices.push_back(base + static_cast<std::uint32_t>(i));
        }
      } else {
        for (std::size_t v = 0; v < count; ++v) mesh.indices.push_back(base + static_cast<std::uint32_t>(v));
      }
    }
  }
  for (int child : node.children) add_node(model, child, world, mesh, depth + 1);
}

}  // namespace

TriangleMesh load_gltf_mesh(const std::filesystem::path& path) {
  tinygltf::Model model;
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(skip_image, nullptr);
  std::string err, warn;
  const bool ok = path.extension() == ".glb" ? loader.LoadBinaryFromFile(&model, &err, &warn, path.string())
                                             : loader.LoadASCIIFromFile(&model, &err, &warn, path.string());
  if (!ok) throw std::runtime_error(path.string() + ": " + err);
  TriangleMesh mesh;
  const int scene = model.defaultScene >= 0 ? model.defaultScene : 0;
  if (model.scenes.empty()) {
    for (std::size_t n = 0; n < model.nodes.size(); ++n) add_node(model, int(n), glm::dmat4(1.0), mesh, 0);
  } else {
    for (int root : model.scenes.at(scene).nodes) add_node(model, root, glm::dmat4(1.0), mesh, 0);
  }
  mesh.validate();
  return mesh;
}

TriangleMesh make_sphere(const glm::dvec3& center, double radius, int segments, int rings) {
  TriangleMesh mesh;
  for (int r = 0; r <= rings; ++r) {
    const double theta = std::numbers::pi * r / rings;
    for (int s = 0; s <= segments; ++s) {
      // The seam column repeats the first one exactly (sin(2 pi) is not 0 in floating point), so
      // the mesh has no crack there.
      const double phi = 2.0 * std::numbers::pi * (s % segments) / segments;
      const glm::dvec3 n(std::sin(theta) * std::sin(phi), std::cos(theta), std::sin(theta) * std::cos(phi));
      mesh.positions.push_back(center + radius * n);
      mesh.normals.push_back(n);
      mesh.texcoords.emplace_back(double(s) / segments, double(r) / rings);
    }
  }
  const auto vertex = [&](int r, int s) { return static_cast<std::uint32_t>(r * (segments + 1) + s); };
  for (int r = 0; r < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      // Skip the degenerate halves of the pole quads.
      if (r != 0) mesh.indices.insert(mesh.indices.end(), {vertex(r, s), vertex(r + 1, s), vertex(r, s + 1)});
      if (r != rings - 1)
        mesh.indices.insert(mesh.indices.end(), {vertex(r, s + 1), vertex(r + 1, s), vertex(r + 1, s + 1)});
    }
  return mesh;
}

TriangleMesh make_square(double half, double z) {
  TriangleMesh mesh;
  mesh.positions = {{-half, -half, z}, {half, -half, z}, {half, half, z}, {-half, half, z}};
  mesh.normals.assign(4, glm::dvec3(0, 0, 1));
  mesh.texcoords = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  mesh.indices = {0, 1, 2, 0, 2, 3};
  return mesh;
}

}  // namespace lightfield::test
