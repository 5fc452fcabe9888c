#include "reference_gltf.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <tiny_gltf.h>

#include <cstring>
#include <functional>
#include <stdexcept>

namespace reftest {
namespace {

double component(const unsigned char* p, int type, bool normalized) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: {
      float f;
      std::memcpy(&f, p, 4);
      return f;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return normalized ? p[0] / 255.0 : p[0];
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
      throw std::runtime_error("reference reader: unsupported component type");
  }
}

std::vector<glm::dvec4> read(const tinygltf::Model& m, int index) {
  const tinygltf::Accessor& a = m.accessors.at(std::size_t(index));
  const int n = tinygltf::GetNumComponentsInType(std::uint32_t(a.type));
  const int size = tinygltf::GetComponentSizeInBytes(std::uint32_t(a.componentType));
  std::vector<glm::dvec4> out(a.count, glm::dvec4(0.0));
  auto decode = [&](const unsigned char* p, glm::dvec4& v) {
    for (int c = 0; c < n; ++c) v[c] = component(p + c * size, a.componentType, a.normalized);
  };
  if (a.bufferView >= 0) {
    const tinygltf::BufferView& bv = m.bufferViews.at(std::size_t(a.bufferView));
    const std::size_t stride = bv.byteStride ? bv.byteStride : std::size_t(n * size);
    const unsigned char* base = m.buffers.at(std::size_t(bv.buffer)).data.data() + bv.byteOffset + a.byteOffset;
    for (std::size_t i = 0; i < a.count; ++i) decode(base + i * stride, out[i]);
  }
  if (a.sparse.isSparse) {
    const auto& iv = m.bufferViews.at(std::size_t(a.sparse.indices.bufferView));
    const auto& vv = m.bufferViews.at(std::size_t(a.sparse.values.bufferView));
    const unsigned char* ib =
        m.buffers.at(std::size_t(iv.buffer)).data.data() + iv.byteOffset + a.sparse.indices.byteOffset;
    const unsigned char* vb =
        m.buffers.at(std::size_t(vv.buffer)).data.data() + vv.byteOffset + a.sparse.values.byteOffset;
    const int isize = tinygltf::GetComponentSizeInBytes(std::uint32_t(a.sparse.indices.componentType));
    for (int k = 0; k < a.sparse.count; ++k) {
      const auto target = std::size_t(component(ib + k * isize, a.sparse.indices.componentType, false));
      decode(vb + std::size_t(k) * std::size_t(n * size), out.at(target));
    }
  }
  return out;
}

glm::dmat4 local(const tinygltf::Node& n) {
  if (n.matrix.size() == 16) return glm::make_mat4(n.matrix.data());
  glm::dmat4 t(1.0), r(1.0), s(1.0);
  if (n.translation.size() == 3) t = glm::translate(t, glm::make_vec3(n.translation.data()));
  if (n.rotation.size() == 4)
    r = glm::mat4_cast(glm::dquat(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]));
  if (n.scale.size() == 3) s = glm::scale(s, glm::make_vec3(n.scale.data()));
  return t * r * s;
}

}  // namespace

std::vector<RefTriangle> reference_triangles(const std::filesystem::path& path) {
  tinygltf::Model m;
  tinygltf::TinyGLTF loader;
  std::string err, warn;
  const bool binary = path.extension() == ".glb";
  if (!(binary ? loader.LoadBinaryFromFile(&m, &err, &warn, path.string())
               : loader.LoadASCIIFromFile(&m, &err, &warn, path.string())))
    throw std::runtime_error("reference reader: " + err);
  std::vector<RefTriangle> out;
  std::function<void(int, const glm::dmat4&)> visit = [&](int ni, const glm::dmat4& parent) {
    const tinygltf::Node& node = m.nodes.at(std::size_t(ni));
    const glm::dmat4 world = parent * local(node);
    if (node.mesh >= 0)
      for (const tinygltf::Primitive& p : m.meshes.at(std::size_t(node.mesh)).primitives) {
        if (p.mode != -1 && p.mode != TINYGLTF_MODE_TRIANGLES)
          throw std::runtime_error("reference reader: triangles only");
        const auto pos = read(m, p.attributes.at("POSITION"));
        std::vector<glm::dvec4> uv(pos.size(), glm::dvec4(0.0));
        if (p.attributes.count("TEXCOORD_0")) uv = read(m, p.attributes.at("TEXCOORD_0"));
        std::vector<std::size_t> idx;
        if (p.indices >= 0)
          for (const auto& v : read(m, p.indices)) idx.push_back(std::size_t(v.x));
        else
          for (std::size_t i = 0; i < pos.size(); ++i) idx.push_back(i);
        const bool double_sided = p.material >= 0 && m.materials.at(std::size_t(p.material)).doubleSided;
        for (std::size_t t = 0; t + 2 < idx.size(); t += 3) {
          RefTriangle tri;
          for (int k = 0; k < 3; ++k) {
            tri.p[k] = glm::dvec3(world * glm::dvec4(glm::dvec3(pos.at(idx[t + k])), 1.0));
            tri.uv[k] = glm::dvec2(uv.at(idx[t + k]));
          }
          tri.double_sided = double_sided;
          out.push_back(tri);
        }
      }
    for (int c : node.children) visit(c, world);
  };
  const int scene = m.defaultScene >= 0 ? m.defaultScene : 0;
  for (int root : m.scenes.at(std::size_t(scene)).nodes) visit(root, glm::dmat4(1.0));
  return out;
}

render::Bounds bounds_of(const std::vector<RefTriangle>& triangles) {
  render::Bounds b;
  for (const auto& t : triangles)
    for (const auto& p : t.p) b.add(p);
  return b;
}

}  // namespace reftest
