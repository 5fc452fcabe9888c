#include "test_meshes.hpp"

#include <cmath>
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

#include "io/gltf_accessors.hpp"

namespace lightfield::test {

namespace {

// Images are not needed for ray casting: accept them without decoding.
bool skip_image(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int, void*) {
  return true;
}

// Accessors through bake's shared glTF decoder (io/gltf_accessors.hpp), as bake and the viewer read them.
std::vector<double> read_accessor(const tinygltf::Model& model, int index, int type, std::initializer_list<int> allowed,
                                  const char* what) {
  try {
    return io::GltfAccessors(model).components(index, type, allowed, what);
  } catch (const io::GltfError& e) {
    throw std::runtime_error(e.what());
  }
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
      const std::vector<double> pos =
          read_accessor(model, pos_it->second, TINYGLTF_TYPE_VEC3, {TINYGLTF_COMPONENT_TYPE_FLOAT}, "POSITION");
      const std::size_t count = pos.size() / 3;
      std::vector<double> nrm, uv;
      if (auto it = prim.attributes.find("NORMAL"); it != prim.attributes.end())
        nrm = read_accessor(model, it->second, TINYGLTF_TYPE_VEC3, {TINYGLTF_COMPONENT_TYPE_FLOAT}, "NORMAL");
      if (auto it = prim.attributes.find("TEXCOORD_0"); it != prim.attributes.end())
        uv = read_accessor(model, it->second, TINYGLTF_TYPE_VEC2,
                           {TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE,
                            TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT},
                           "TEXCOORD_0");
      // Either every primitive has normals (texcoords) or the mesh has none.
      const bool first = mesh.positions.empty();
      const bool with_normals = !nrm.empty() && (first || !mesh.normals.empty());
      const bool with_uv = !uv.empty() && (first || !mesh.texcoords.empty());
      if (!with_normals) mesh.normals.clear();
      if (!with_uv) mesh.texcoords.clear();
      const auto base = static_cast<std::uint32_t>(mesh.positions.size());
      for (std::size_t v = 0; v < count; ++v) {
        const glm::dvec4 p = world * glm::dvec4(pos[3 * v], pos[3 * v + 1], pos[3 * v + 2], 1.0);
        mesh.positions.push_back(from_glm(glm::dvec3(p)));
        if (with_normals)
          mesh.normals.push_back(
              from_glm(glm::normalize(normal_matrix * glm::dvec3(nrm[3 * v], nrm[3 * v + 1], nrm[3 * v + 2]))));
        if (with_uv) mesh.texcoords.push_back({uv[2 * v], uv[2 * v + 1]});
      }
      if (prim.indices >= 0) {
        int index_type = 0;
        try {
          for (std::uint32_t i : io::GltfAccessors(model).indices(prim.indices, count, index_type))
            mesh.indices.push_back(base + i);
        } catch (const io::GltfError& e) {
          throw std::runtime_error(e.what());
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
      mesh.positions.push_back(from_glm(center + radius * n));
      mesh.normals.push_back(from_glm(n));
      mesh.texcoords.push_back({double(s) / segments, double(r) / rings});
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
  mesh.normals.assign(4, shading::Vec3<double>(0, 0, 1));
  mesh.texcoords = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  mesh.indices = {0, 1, 2, 0, 2, 3};
  return mesh;
}

TriangleMesh make_two_spheres() {
  TriangleMesh m = make_sphere({0.0, 0.0, 0.0}, 1.0, 24, 12);
  const TriangleMesh small = make_sphere({0.7, 0.6, 0.8}, 0.5, 16, 8);
  const auto offset = std::uint32_t(m.positions.size());
  m.positions.insert(m.positions.end(), small.positions.begin(), small.positions.end());
  m.normals.insert(m.normals.end(), small.normals.begin(), small.normals.end());
  m.texcoords.insert(m.texcoords.end(), small.texcoords.begin(), small.texcoords.end());
  for (std::uint32_t i : small.indices) m.indices.push_back(i + offset);
  return m;
}

}  // namespace lightfield::test
