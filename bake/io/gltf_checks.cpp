#include "io/gltf_checks.hpp"

#include <tiny_gltf.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>

namespace io {

namespace {

using nlohmann::json;

// The JSON text of a .gltf, or the JSON chunk of a .glb; empty when it cannot be found (tinygltf
// has reported that already).
std::string raw_json(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.size() >= 20 && bytes.compare(0, 4, "glTF") == 0) {
    std::uint32_t length = 0, type = 0;
    std::memcpy(&length, bytes.data() + 12, 4);
    std::memcpy(&type, bytes.data() + 16, 4);
    if (type != 0x4E4F534Au || length > bytes.size() - 20) return {};
    return bytes.substr(20, length);
  }
  return bytes;
}

// A size-like member (`byteOffset` ...) must be a non-negative integer when present.
std::string check_size(const json& owner, const char* key, const std::string& where) {
  if (!owner.is_object() || !owner.contains(key)) return {};
  const json& v = owner[key];
  if (v.is_number_unsigned()) return {};
  if (v.is_number_integer() && v.get<std::int64_t>() < 0)
    return where + "." + key + " is " + v.dump() + ": a byte offset, length, stride or count cannot be negative";
  return where + "." + key + " is " + v.dump() + ", not a non-negative integer";
}

std::string check_sizes(const json& doc) {
  if (!doc.is_object()) return {};
  std::string e;
  auto each = [&](const char* array, auto&& check) {
    if (!doc.contains(array) || !doc[array].is_array()) return;
    for (std::size_t i = 0; i < doc[array].size() && e.empty(); ++i)
      check(doc[array][i], std::string(array) + "[" + std::to_string(i) + "]");
  };
  each("bufferViews", [&](const json& v, const std::string& w) {
    for (const char* key : {"byteOffset", "byteLength", "byteStride"})
      if (e.empty()) e = check_size(v, key, w);
  });
  each("accessors", [&](const json& a, const std::string& w) {
    for (const char* key : {"byteOffset", "count"})
      if (e.empty()) e = check_size(a, key, w);
    if (e.empty() && a.is_object() && a.contains("sparse") && a["sparse"].is_object()) {
      const json& s = a["sparse"];
      if (e.empty()) e = check_size(s, "count", w + ".sparse");
      for (const char* part : {"indices", "values"})
        if (e.empty() && s.contains(part)) e = check_size(s[part], "byteOffset", w + ".sparse." + part);
    }
  });
  each("buffers", [&](const json& b, const std::string& w) { e = check_size(b, "byteLength", w); });
  return e;
}

std::string named(const std::string& what, std::size_t i, const std::string& name) {
  return what + "[" + std::to_string(i) + "]" + (name.empty() ? "" : " ('" + name + "')");
}

std::string weights_text(const std::vector<double>& w) {
  std::string s;
  for (std::size_t k = 0; k < w.size(); ++k) s += (k ? ", " : "") + json(w[k]).dump();
  return "[" + s + "]";
}

bool any_non_zero(const std::vector<double>& w) {
  for (double x : w)
    if (x != 0.0) return true;
  return false;
}

}  // namespace

bool is_skinned_node(const tinygltf::Model& model, int node) {
  return node >= 0 && static_cast<std::size_t>(node) < model.nodes.size() &&
         model.nodes[static_cast<std::size_t>(node)].skin >= 0 && model.nodes[static_cast<std::size_t>(node)].mesh >= 0;
}

std::string check_gltf_sizes(const std::filesystem::path& file) {
  const json doc = json::parse(raw_json(file), nullptr, /*allow_exceptions=*/false);
  return doc.is_discarded() ? std::string() : check_sizes(doc);
}

GltfReport check_gltf_document(const tinygltf::Model& model) {
  GltfReport r;
  const char* why = ": applying morph targets is not supported, and the shape at weight 0 is another surface";
  for (std::size_t i = 0; i < model.meshes.size(); ++i)
    if (any_non_zero(model.meshes[i].weights)) {
      r.error = named("meshes", i, model.meshes[i].name) + " has morph target weights " +
                weights_text(model.meshes[i].weights) + why;
      return r;
    }
  for (std::size_t i = 0; i < model.nodes.size(); ++i) {
    if (any_non_zero(model.nodes[i].weights)) {
      r.error = named("nodes", i, model.nodes[i].name) + " has morph target weights " +
                weights_text(model.nodes[i].weights) + why;
      return r;
    }
    if (is_skinned_node(model, static_cast<int>(i)))
      r.notes.push_back(named("nodes", i, model.nodes[i].name) +
                        " is a skinned mesh: read in its bind pose (the positions as stored; joints, animations "
                        "and the node's own transform are not applied)");
  }
  return r;
}

}  // namespace io
