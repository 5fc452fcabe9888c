#pragma once
// Hostile glTF meshes for the stress tests (and as fuzzing seeds): one triangle list with
// POSITION, optional NORMAL, TEXCOORD_0 and u32 indices in one buffer given as a base64 data URI,
// so every case is a single self-contained .gltf file. Values are written as given: NaN, infinities,
// degenerate triangles and zero-area UV triangles included. Accessor min/max are left out (JSON has
// no NaN).
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

namespace shadebake::stress {

struct HostileMesh {
  std::string name;
  std::vector<float> positions;  // 3 per vertex
  std::vector<float> normals;    // 3 per vertex, or empty
  std::vector<float> texcoords;  // 2 per vertex
  std::vector<std::uint32_t> indices;
};

inline std::string base64(const std::vector<unsigned char>& bytes) {
  static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = (bytes[i] << 16) | (bytes[i + 1] << 8) | bytes[i + 2];
    out += t[(v >> 18) & 63], out += t[(v >> 12) & 63], out += t[(v >> 6) & 63], out += t[v & 63];
  }
  if (i + 1 == bytes.size()) {
    const unsigned v = bytes[i] << 16;
    out += t[(v >> 18) & 63], out += t[(v >> 12) & 63], out += "==";
  } else if (i + 2 == bytes.size()) {
    const unsigned v = (bytes[i] << 16) | (bytes[i + 1] << 8);
    out += t[(v >> 18) & 63], out += t[(v >> 12) & 63], out += t[(v >> 6) & 63], out += '=';
  }
  return out;
}

inline std::string gltf_text(const HostileMesh& m) {
  std::vector<unsigned char> bin;
  auto append = [&](const void* p, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(p);
    bin.insert(bin.end(), b, b + n);
    while (bin.size() % 4) bin.push_back(0);
  };
  const std::size_t vertices = m.positions.size() / 3;
  const std::size_t pos_off = bin.size();
  append(m.positions.data(), m.positions.size() * 4);
  const std::size_t nrm_off = bin.size();
  if (!m.normals.empty()) append(m.normals.data(), m.normals.size() * 4);
  const std::size_t uv_off = bin.size();
  append(m.texcoords.data(), m.texcoords.size() * 4);
  const std::size_t idx_off = bin.size();
  append(m.indices.data(), m.indices.size() * 4);
  std::string views = "{\"buffer\":0,\"byteOffset\":" + std::to_string(pos_off) +
                      ",\"byteLength\":" + std::to_string(m.positions.size() * 4) + "}";
  std::string accessors =
      "{\"bufferView\":0,\"componentType\":5126,\"count\":" + std::to_string(vertices) + ",\"type\":\"VEC3\"}";
  std::string attributes = "\"POSITION\":0";
  int next = 1;
  if (!m.normals.empty()) {
    views += ",{\"buffer\":0,\"byteOffset\":" + std::to_string(nrm_off) +
             ",\"byteLength\":" + std::to_string(m.normals.size() * 4) + "}";
    accessors += ",{\"bufferView\":" + std::to_string(next) +
                 ",\"componentType\":5126,\"count\":" + std::to_string(vertices) + ",\"type\":\"VEC3\"}";
    attributes += ",\"NORMAL\":" + std::to_string(next);
    ++next;
  }
  views += ",{\"buffer\":0,\"byteOffset\":" + std::to_string(uv_off) +
           ",\"byteLength\":" + std::to_string(m.texcoords.size() * 4) + "}";
  accessors += ",{\"bufferView\":" + std::to_string(next) +
               ",\"componentType\":5126,\"count\":" + std::to_string(m.texcoords.size() / 2) + ",\"type\":\"VEC2\"}";
  attributes += ",\"TEXCOORD_0\":" + std::to_string(next);
  ++next;
  views += ",{\"buffer\":0,\"byteOffset\":" + std::to_string(idx_off) +
           ",\"byteLength\":" + std::to_string(m.indices.size() * 4) + "}";
  accessors += ",{\"bufferView\":" + std::to_string(next) +
               ",\"componentType\":5125,\"count\":" + std::to_string(m.indices.size()) + ",\"type\":\"SCALAR\"}";
  const int index_accessor = next;
  return "{\"asset\":{\"version\":\"2.0\"},\"scene\":0,\"scenes\":[{\"nodes\":[0]}],\"nodes\":[{\"mesh\":0}],"
         "\"meshes\":[{\"primitives\":[{\"attributes\":{" +
         attributes + "},\"indices\":" + std::to_string(index_accessor) + "}]}],\"accessors\":[" + accessors +
         "],\"bufferViews\":[" + views + "],\"buffers\":[{\"byteLength\":" + std::to_string(bin.size()) +
         ",\"uri\":\"data:application/octet-stream;base64," + base64(bin) + "\"}]}";
}

inline void write_gltf(const HostileMesh& m, const std::filesystem::path& path) {
  std::ofstream(path, std::ios::binary) << gltf_text(m);
}

// A good quad (two triangles over the whole UV square) plus the hostile part, so that there is
// something to bake beside it; `hostile` lists extra vertices (position, uv) and triangles.
inline HostileMesh with_good_quad(std::string name) {
  HostileMesh m;
  m.name = std::move(name);
  m.positions = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
  m.normals = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
  m.texcoords = {0, 1, 0.5f, 1, 0.5f, 0.5f, 0, 0.5f};
  m.indices = {0, 1, 2, 0, 2, 3};
  return m;
}

inline void add_triangle(HostileMesh& m, const float p[9], const float uv[6], const float n[3] = nullptr) {
  const auto base = static_cast<std::uint32_t>(m.positions.size() / 3);
  for (int k = 0; k < 9; ++k) m.positions.push_back(p[k]);
  for (int k = 0; k < 6; ++k) m.texcoords.push_back(uv[k]);
  for (int v = 0; v < 3; ++v)
    for (int k = 0; k < 3; ++k) m.normals.push_back(n ? n[k] : (k == 2 ? 1.0f : 0.0f));
  m.indices.insert(m.indices.end(), {base, base + 1, base + 2});
}

// The catalogue: each case names what is wrong with it.
inline std::vector<HostileMesh> hostile_meshes() {
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  const float good_uv[6] = {0.6f, 0.1f, 0.9f, 0.1f, 0.9f, 0.4f};
  const float good_p[9] = {2, 0, 0, 3, 0, 0, 3, 1, 0};
  std::vector<HostileMesh> out;
  {
    HostileMesh m = with_good_quad("degenerate_3d");  // all three corners at one point
    const float p[9] = {2, 2, 2, 2, 2, 2, 2, 2, 2};
    add_triangle(m, p, good_uv);
    out.push_back(m);
  }
  {
    HostileMesh m = with_good_quad("collinear_3d");
    const float p[9] = {0, 0, 0, 1, 1, 1, 2, 2, 2};
    add_triangle(m, p, good_uv);
    out.push_back(m);
  }
  {
    HostileMesh m = with_good_quad("zero_uv_area");  // a real triangle whose UVs coincide
    const float uv[6] = {0.7f, 0.2f, 0.7f, 0.2f, 0.7f, 0.2f};
    add_triangle(m, good_p, uv);
    out.push_back(m);
  }
  {
    HostileMesh m = with_good_quad("collinear_uv");
    const float uv[6] = {0.6f, 0.6f, 0.7f, 0.7f, 0.8f, 0.8f};
    add_triangle(m, good_p, uv);
    out.push_back(m);
  }
  {
    HostileMesh m = with_good_quad("sliver_uv");  // UV area ~1e-12
    const float uv[6] = {0.6f, 0.6f, 0.9f, 0.6f, 0.75f, 0.6000001f};
    add_triangle(m, good_p, uv);
    out.push_back(m);
  }
  {
    HostileMesh m = with_good_quad("nan_position");
    const float p[9] = {2, 0, 0, nan, 0, 0, 3, 1, 0};
    add_triangle(m, p, good_uv);
    out.push_back(m);
  }
  {
    HostileMesh m = with_good_quad("inf_position");
    const float p[9] = {2, 0, 0, inf, 0, 0, 3, -inf, 0};
    add_triangle(m, p, good_uv);
    out.push_back(m);
  }
  {
    HostileMesh m = with_good_quad("huge_position");  // near float's largest
    const float p[9] = {3e38f, 0, 0, -3e38f, 1, 0, 0, 3e38f, 0};
    add_triangle(m, p, good_uv);
    out.push_back(m);
  }
  {
    HostileMesh m = with_good_quad("nan_texcoord");
    const float uv[6] = {0.6f, 0.1f, nan, 0.1f, 0.9f, 0.4f};
    add_triangle(m, good_p, uv);
    out.push_back(m);
  }
  {
    HostileMesh m = with_good_quad("inf_texcoord");
    const float uv[6] = {0.6f, 0.1f, inf, 0.1f, 0.9f, -inf};
    add_triangle(m, good_p, uv);
    out.push_back(m);
  }
  {
    HostileMesh m = with_good_quad("uv_far_outside");  // legal, but far off the unit square
    const float uv[6] = {-1e6f, -3.0f, 7.0f, 1e6f, 0.5f, 0.5f};
    add_triangle(m, good_p, uv);
    out.push_back(m);
  }
  {
    HostileMesh m = with_good_quad("nan_normal");
    const float n[3] = {nan, nan, nan};
    add_triangle(m, good_p, good_uv, n);
    out.push_back(m);
  }
  {
    HostileMesh m = with_good_quad("zero_normal");
    const float n[3] = {0, 0, 0};
    add_triangle(m, good_p, good_uv, n);
    out.push_back(m);
  }
  {
    HostileMesh m;  // nothing but degenerate triangles: nothing to bake
    m.name = "only_degenerate";
    const float p[9] = {1, 1, 1, 1, 1, 1, 1, 1, 1};
    const float uv[6] = {0.5f, 0.5f, 0.5f, 0.5f, 0.5f, 0.5f};
    add_triangle(m, p, uv);
    out.push_back(m);
  }
  {
    HostileMesh m = with_good_quad("index_out_of_range");
    m.indices.insert(m.indices.end(), {0, 1, 4000000000u});
    out.push_back(m);
  }
  return out;
}

}  // namespace shadebake::stress
