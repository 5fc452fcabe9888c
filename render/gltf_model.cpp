#include "render/gltf_model.hpp"

#include "render/load_error.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

// Debian's tinygltf is a shared library with the implementation compiled in: include the header
// only (no TINYGLTF_IMPLEMENTATION). Images are decoded through OpenImageIO by our own callback.
#include <tiny_gltf.h>

#include "io/confined_gltf.hpp"
#include "io/gltf_accessors.hpp"
#include "io/gltf_checks.hpp"

#include <algorithm>
#include <cstring>
#include <functional>
#include <limits>
#include <optional>

namespace render {
namespace {

namespace tg = tinygltf;

// Everything the image callback produces, indexed like model.images.
struct DecodedImages {
  const tg::Model* model = nullptr;  // the model being loaded (its buffers and views come first)
  std::vector<Image> images;
};

bool decode_image_callback(tg::Image* image, const int index, std::string* err, std::string*, int, int,
                           const unsigned char* bytes, int size, void* user) {
  auto* decoded = static_cast<DecodedImages*>(user);
  if (decoded->images.size() <= std::size_t(index)) decoded->images.resize(std::size_t(index) + 1);
  const std::string name =
      "image " + std::to_string(index) +
      (image->uri.empty() || image->uri.rfind("data:", 0) == 0 ? std::string() : " (" + image->uri + ")");
  // An image in a bufferView: tinygltf hands over the view's bytes without checking that the view
  // lies inside its buffer (it checks only the indices), so a view running past the end would be
  // read beyond the buffer.
  if (image->bufferView >= 0 && decoded->model) {
    const tg::BufferView& view = decoded->model->bufferViews.at(std::size_t(image->bufferView));
    const std::size_t have = decoded->model->buffers.at(std::size_t(view.buffer)).data.size();
    if (view.byteOffset > have || view.byteLength > have - view.byteOffset) {
      if (err)
        *err += name + ": bufferView " + std::to_string(image->bufferView) + " (bytes " +
                std::to_string(view.byteOffset) + " + " + std::to_string(view.byteLength) +
                ") runs past the end of buffer " + std::to_string(view.buffer) + " (" + std::to_string(have) +
                " bytes)";
      return false;
    }
  }
  try {
    Image img = decode_image({bytes, std::size_t(std::max(size, 0))}, name, 4);
    image->width = img.width;
    image->height = img.height;
    image->component = 4;
    image->bits = 8;
    decoded->images[std::size_t(index)] = std::move(img);
  } catch (const LoadError& e) {
    if (err) *err += e.what();
    return false;
  }
  return true;
}

// The shared accessor decoder (bake/io/gltf_accessors.hpp) with the viewer's errors: every
// problem is a LoadError "<file>: <what>".
class Reader {
 public:
  Reader(const tg::Model& gltf, const std::filesystem::path& path) : accessors_(gltf), file_(path.string()) {}

  [[noreturn]] void fail(const std::string& what) const { throw LoadError(file_ + ": " + what); }

  std::vector<float> floats(int accessor_index, int type, std::initializer_list<int> allowed,
                            const std::string& what) const {
    const std::vector<double> values =
        checked([&] { return accessors_.components(accessor_index, type, allowed, what); });
    return std::vector<float>(values.begin(), values.end());
  }
  std::vector<std::uint32_t> indices(int accessor_index, std::size_t vertex_count, int& component_type) const {
    return checked([&] { return accessors_.indices(accessor_index, vertex_count, component_type); });
  }
  std::size_t count(int accessor_index, const std::string& what) const {
    return checked([&] { return accessors_.count(accessor_index, what); });
  }

 private:
  template <class F>
  auto checked(F&& f) const -> decltype(f()) {
    try {
      return f();
    } catch (const io::GltfError& e) {
      fail(e.what());
    }
  }

  io::GltfAccessors accessors_;
  std::string file_;
};

Sampler convert_sampler(const tg::Sampler& s) {
  Sampler out;
  auto filter = [](int f, Filter fallback) {
    switch (f) {
      case TINYGLTF_TEXTURE_FILTER_NEAREST:
      case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_NEAREST:
      case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_LINEAR:
        return Filter::Nearest;
      case -1:
        return fallback;
      default:
        return Filter::Linear;
    }
  };
  auto wrap = [](int w) {
    switch (w) {
      case TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE:
        return Wrap::ClampToEdge;
      case TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT:
        return Wrap::MirroredRepeat;
      default:
        return Wrap::Repeat;
    }
  };
  out.mag = filter(s.magFilter, Filter::Linear);
  out.min = filter(s.minFilter, Filter::Linear);
  switch (s.minFilter) {
    case TINYGLTF_TEXTURE_FILTER_NEAREST:
    case TINYGLTF_TEXTURE_FILTER_LINEAR:
      out.mip = MipFilter::None;
      break;
    case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_NEAREST:
    case TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_NEAREST:
      out.mip = MipFilter::Nearest;
      break;
    default:
      out.mip = MipFilter::Linear;
      break;  // includes "not given"
  }
  out.wrap_s = wrap(s.wrapS);
  out.wrap_t = wrap(s.wrapT);
  return out;
}

glm::dmat4 local_transform(const tg::Node& n) {
  if (n.matrix.size() == 16) return glm::make_mat4(n.matrix.data());  // column-major, as glTF
  glm::dmat4 m(1.0);
  if (n.translation.size() == 3)
    m = glm::translate(m, glm::dvec3(n.translation[0], n.translation[1], n.translation[2]));
  if (n.rotation.size() == 4)  // glTF stores (x, y, z, w); glm's constructor takes (w, x, y, z)
    m = m * glm::mat4_cast(glm::dquat(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]));
  if (n.scale.size() == 3) m = glm::scale(m, glm::dvec3(n.scale[0], n.scale[1], n.scale[2]));
  return m;
}

// Flat normals for a triangle list: every triangle gets its own three vertices.
void compute_flat_normals(Primitive& p) {
  std::vector<Vertex> flat;
  const bool indexed = p.index_width != IndexWidth::None;
  const std::size_t n = indexed ? p.indices.size() : p.vertices.size();
  flat.reserve(n);
  for (std::size_t t = 0; t + 2 < n; t += 3) {
    Vertex v[3];
    for (int k = 0; k < 3; ++k) v[k] = p.vertices[indexed ? p.indices[t + k] : t + k];
    glm::vec3 normal = glm::cross(v[1].position - v[0].position, v[2].position - v[0].position);
    const float len = glm::length(normal);
    normal = len > 0.0f ? normal / len : glm::vec3(0, 0, 1);  // degenerate: any unit vector
    for (auto& x : v) {
      x.normal = normal;
      flat.push_back(x);
    }
  }
  p.vertices = std::move(flat);
  p.indices.clear();
  p.index_width = IndexWidth::None;
  p.normals_computed = true;
}

}  // namespace

const GltfMaterial& Model::material(int index) const {
  static const GltfMaterial kDefault{};
  return index >= 0 && std::size_t(index) < materials.size() ? materials[std::size_t(index)] : kDefault;
}

Model load_gltf(const std::filesystem::path& path) { return load_gltf(path, nullptr); }

Model load_gltf(const std::filesystem::path& path, std::vector<std::filesystem::path>* opened) {
  const std::string file = path.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw LoadError(file + ": file not found");

  tg::Model g;
  tg::TinyGLTF loader;
  DecodedImages decoded;
  decoded.model = &g;
  loader.SetImageLoader(&decode_image_callback, &decoded);
  // Every buffer and image the file names must stay inside its folder: the same rule
  // and code as bake's reader; tinygltf alone opens `../`, absolute paths and symlinks out of it.
  std::optional<io::ConfinedFiles> files;
  try {
    files.emplace(path);
  } catch (const io::ConfinementError& e) {
    throw LoadError(file + ": cannot resolve its folder: " + e.what());
  }
  loader.SetFsCallbacks(io::confined_gltf_callbacks(*files));
  std::string err, warn;
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (const std::string e = io::check_gltf_sizes(files->file()); !e.empty()) throw LoadError(file + ": " + e);
  bool ok;
  try {
    ok = ext == ".glb" ? loader.LoadBinaryFromFile(&g, &err, &warn, files->file())
                       : loader.LoadASCIIFromFile(&g, &err, &warn, files->file());
  } catch (const std::exception& e) {  // nlohmann::json throws on some malformed input
    throw LoadError(file + ": malformed glTF: " + e.what());
  }
  if (opened) *opened = files->opened();
  // A refused image is only a warning to tinygltf: the refusal is an error whether or not it failed.
  if (!files->first_refusal().empty()) throw LoadError(file + ": refused URI " + files->first_refusal());
  if (!ok) throw LoadError(file + ": malformed glTF: " + (err.empty() ? warn : err));

  Model model;
  model.source = path;
  // A required extension changes what the data means (compressed or quantised geometry, ...):
  // drawing the file without it would show something else.
  for (const std::string& ext : g.extensionsRequired)
    throw LoadError(file + ": requires the glTF extension " + ext + ", which the viewer does not support");
  {
    io::GltfReport report = io::check_gltf_document(g);
    if (!report.error.empty()) throw LoadError(file + ": " + report.error);
    for (std::string& note : report.notes) model.warnings.push_back(std::move(note));
  }
  Reader read(g, path);
  decoded.images.resize(g.images.size());

  // Images and textures. An image that could not be read (tinygltf only warns about a missing
  // external file) is an error as soon as a material uses it.
  for (std::size_t i = 0; i < g.images.size(); ++i) model.images.push_back(std::move(decoded.images[i]));
  for (std::size_t i = 0; i < g.textures.size(); ++i) {
    const tg::Texture& t = g.textures[i];
    Texture tex;
    tex.image = t.source;
    if (t.sampler >= 0) {
      if (std::size_t(t.sampler) >= g.samplers.size())
        read.fail("texture " + std::to_string(i) + " names sampler " + std::to_string(t.sampler) +
                  ", which does not exist");
      tex.sampler = convert_sampler(g.samplers[std::size_t(t.sampler)]);
    }
    model.textures.push_back(tex);
  }

  for (std::size_t i = 0; i < g.materials.size(); ++i) {
    const tg::Material& m = g.materials[i];
    GltfMaterial mat;
    mat.name = m.name;
    const auto& f = m.pbrMetallicRoughness.baseColorFactor;
    if (f.size() == 4) mat.base_color_factor = glm::vec4(float(f[0]), float(f[1]), float(f[2]), float(f[3]));
    const int tex = m.pbrMetallicRoughness.baseColorTexture.index;
    if (tex >= 0) {
      if (std::size_t(tex) >= model.textures.size())
        read.fail("material " + std::to_string(i) + " names texture " + std::to_string(tex) + ", which does not exist");
      const int image = model.textures[std::size_t(tex)].image;
      if (image < 0 || std::size_t(image) >= model.images.size())
        read.fail("texture " + std::to_string(tex) + " has no image source");
      if (model.images[std::size_t(image)].empty()) {
        const std::string uri = g.images[std::size_t(image)].uri;
        read.fail("missing texture: image " + std::to_string(image) + (uri.empty() ? std::string() : " (" + uri + ")") +
                  " could not be read");
      }
      mat.base_color_texture = tex;
      mat.base_color_texcoord = m.pbrMetallicRoughness.baseColorTexture.texCoord;
    }
    if (m.alphaMode == "MASK")
      mat.alpha_mode = AlphaMode::Mask;
    else if (m.alphaMode == "BLEND")
      mat.alpha_mode = AlphaMode::Blend;
    else if (m.alphaMode == "OPAQUE" || m.alphaMode.empty())
      mat.alpha_mode = AlphaMode::Opaque;
    else
      read.fail("material " + std::to_string(i) + " has unknown alphaMode '" + m.alphaMode + "'");
    mat.alpha_cutoff = float(m.alphaCutoff);
    mat.double_sided = m.doubleSided;
    model.materials.push_back(mat);
  }

  // Meshes.
  for (std::size_t mi = 0; mi < g.meshes.size(); ++mi) {
    const tg::Mesh& gm = g.meshes[mi];
    Mesh mesh;
    mesh.name = gm.name;
    for (std::size_t pi = 0; pi < gm.primitives.size(); ++pi) {
      const tg::Primitive& gp = gm.primitives[pi];
      const std::string where = "mesh " + std::to_string(mi) + " primitive " + std::to_string(pi);
      if (gp.mode != TINYGLTF_MODE_TRIANGLES && gp.mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
          gp.mode != TINYGLTF_MODE_TRIANGLE_FAN && gp.mode != -1) {
        model.warnings.push_back(where + ": not triangles (mode " + std::to_string(gp.mode) + "), skipped");
        continue;
      }
      const int mode = gp.mode == -1 ? TINYGLTF_MODE_TRIANGLES : gp.mode;
      if (gp.material >= 0 && std::size_t(gp.material) >= model.materials.size())
        read.fail(where + ": material " + std::to_string(gp.material) + " does not exist");
      auto pos_it = gp.attributes.find("POSITION");
      if (pos_it == gp.attributes.end()) read.fail(where + ": no POSITION attribute");
      const std::vector<float> pos =
          read.floats(pos_it->second, TINYGLTF_TYPE_VEC3, {TINYGLTF_COMPONENT_TYPE_FLOAT}, where + " POSITION");
      const std::size_t n = pos.size() / 3;
      for (float v : pos)
        if (!std::isfinite(v)) read.fail(where + " POSITION: not a finite number");

      Primitive prim;
      prim.material = gp.material;
      prim.vertices.resize(n);
      for (std::size_t v = 0; v < n; ++v) {
        prim.vertices[v].position = glm::vec3(pos[3 * v], pos[3 * v + 1], pos[3 * v + 2]);
        prim.vertices[v].normal = glm::vec3(0, 0, 1);
        prim.vertices[v].uv = glm::vec2(0);
      }
      auto read_optional = [&](const std::string& name, int type,
                               std::initializer_list<int> allowed) -> std::vector<float> {
        auto it = gp.attributes.find(name);
        if (it == gp.attributes.end()) return {};
        if (read.count(it->second, where + " " + name) != n)
          read.fail(where + ": " + name + " has " + std::to_string(read.count(it->second, name)) +
                    " elements but POSITION has " + std::to_string(n));
        return read.floats(it->second, type, allowed, where + " " + name);
      };
      const std::vector<float> normals = read_optional("NORMAL", TINYGLTF_TYPE_VEC3, {TINYGLTF_COMPONENT_TYPE_FLOAT});
      const int texcoord = model.material(gp.material).base_color_texcoord;
      const std::vector<float> uvs =
          read_optional("TEXCOORD_" + std::to_string(texcoord), TINYGLTF_TYPE_VEC2,
                        {TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE,
                         TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT});
      // Non-finite normals or texture coordinates poison shading and sampling as much as positions.
      for (float v : normals)
        if (!std::isfinite(v)) read.fail(where + " NORMAL: not a finite number");
      for (float v : uvs)
        if (!std::isfinite(v)) read.fail(where + " TEXCOORD_" + std::to_string(texcoord) + ": not a finite number");
      for (std::size_t v = 0; v < n && !normals.empty(); ++v)
        prim.vertices[v].normal = glm::vec3(normals[3 * v], normals[3 * v + 1], normals[3 * v + 2]);
      for (std::size_t v = 0; v < n && !uvs.empty(); ++v) prim.vertices[v].uv = glm::vec2(uvs[2 * v], uvs[2 * v + 1]);

      std::vector<std::uint32_t> ids;
      int index_type = -1;
      if (gp.indices >= 0) {
        ids = read.indices(gp.indices, n, index_type);
      } else {
        ids.resize(n);
        for (std::size_t v = 0; v < n; ++v) ids[v] = std::uint32_t(v);
      }
      ids = io::triangle_list(mode, ids);
      if (ids.size() % 3 != 0)
        read.fail(where + ": " + std::to_string(ids.size()) + " vertices do not make whole triangles");
      if (gp.indices >= 0 || mode != TINYGLTF_MODE_TRIANGLES) {
        prim.indices = std::move(ids);
        prim.index_width =
            (index_type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT || n > 65535) ? IndexWidth::U32 : IndexWidth::U16;
      }
      if (normals.empty()) compute_flat_normals(prim);
      if (prim.triangle_count() == 0) {
        model.warnings.push_back(where + ": no triangles, skipped");
        continue;
      }
      mesh.primitives.push_back(std::move(prim));
    }
    model.meshes.push_back(std::move(mesh));
  }

  // Node hierarchy: the default scene (or scene 0, or every root node when there are no scenes).
  std::vector<int> roots;
  if (!g.scenes.empty()) {
    const int s = g.defaultScene >= 0 ? g.defaultScene : 0;
    if (std::size_t(s) >= g.scenes.size()) read.fail("default scene " + std::to_string(s) + " does not exist");
    roots = g.scenes[std::size_t(s)].nodes;
  } else {
    std::vector<bool> is_child(g.nodes.size(), false);
    for (const auto& n : g.nodes)
      for (int c : n.children)
        if (c >= 0 && std::size_t(c) < g.nodes.size()) is_child[std::size_t(c)] = true;
    for (std::size_t i = 0; i < g.nodes.size(); ++i)
      if (!is_child[i]) roots.push_back(int(i));
  }
  std::vector<bool> on_path(g.nodes.size(), false);
  std::function<void(int, const glm::dmat4&)> visit = [&](int index, const glm::dmat4& parent) {
    if (index < 0 || std::size_t(index) >= g.nodes.size())
      read.fail("node " + std::to_string(index) + " does not exist");
    if (on_path[std::size_t(index)]) read.fail("node " + std::to_string(index) + " is its own ancestor");
    on_path[std::size_t(index)] = true;
    const tg::Node& node = g.nodes[std::size_t(index)];
    const glm::dmat4 world = parent * local_transform(node);
    if (node.mesh >= 0) {
      if (std::size_t(node.mesh) >= model.meshes.size())
        read.fail("node " + std::to_string(index) + " names mesh " + std::to_string(node.mesh) +
                  ", which does not exist");
      // A skinned mesh in its bind pose: the node's own transform does not apply (gltf_checks.hpp).
      model.instances.push_back({node.mesh, io::is_skinned_node(g, index) ? glm::dmat4(1.0) : world});
    }
    for (int c : node.children) visit(c, world);
    on_path[std::size_t(index)] = false;
  };
  for (int r : roots) visit(r, glm::dmat4(1.0));

  std::size_t triangles = 0;
  for (const MeshInstance& inst : model.instances)
    for (const Primitive& p : model.meshes[std::size_t(inst.mesh)].primitives) {
      triangles += p.triangle_count();
      for (const Vertex& v : p.vertices)
        model.bounds.add(glm::dvec3(inst.world * glm::dvec4(glm::dvec3(v.position), 1.0)));
    }
  if (triangles == 0) read.fail("nothing to draw (no triangles in the scene's nodes)");
  return model;
}

}  // namespace render
