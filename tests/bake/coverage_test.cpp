// A glTF model bakes with the right coverage. The UV triangles are read
// with tinygltf directly and rasterised here by dense point tests, independently of the baker's
// own overlap tests; the bake's files on disk are then checked texel by texel: every texel with
// surface inside it is baked, every texel farther than the dilation from the charts stays empty
// (zero value, zero error), and the error map is zero outside the charts.
#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <nlohmann/json.hpp>

#include "bake_runner.hpp"
#include "io/image_io.hpp"
#include "surface/gltf_io.hpp"
#include "surface/teapot.hpp"

using namespace bake::testing;

namespace {

const char* kArith = "aa";

struct Tri {
  double s[3], t[3];
};

// Reads vector attribute i (float, n components) of an accessor.
std::vector<std::array<double, 3>> read_floats(const tinygltf::Model& model, int accessor, int n) {
  const auto& acc = model.accessors.at(static_cast<std::size_t>(accessor));
  EXPECT_EQ(acc.componentType, TINYGLTF_COMPONENT_TYPE_FLOAT);
  const auto& view = model.bufferViews.at(static_cast<std::size_t>(acc.bufferView));
  const auto& buf = model.buffers.at(static_cast<std::size_t>(view.buffer));
  const std::size_t stride = view.byteStride ? view.byteStride : 4 * static_cast<std::size_t>(n);
  std::vector<std::array<double, 3>> out(acc.count);
  for (std::size_t i = 0; i < acc.count; ++i) {
    float f[3] = {0, 0, 0};
    std::memcpy(f, buf.data.data() + view.byteOffset + acc.byteOffset + i * stride, 4 * static_cast<std::size_t>(n));
    out[i] = {f[0], f[1], f[2]};
  }
  return out;
}

// Every TEXCOORD_0 triangle of every mesh primitive that is a real piece of surface (nonzero
// area in space: triangles collapsed to a line or a point, such as the teapot's poles, hold no
// surface). Node transforms do not move texture space.
std::vector<Tri> uv_triangles(const fs::path& file) {
  tinygltf::TinyGLTF loader;
  tinygltf::Model model;
  std::string err, warn;
  const bool ok = file.extension() == ".glb" ? loader.LoadBinaryFromFile(&model, &err, &warn, file.string())
                                             : loader.LoadASCIIFromFile(&model, &err, &warn, file.string());
  EXPECT_TRUE(ok) << err;
  std::vector<Tri> tris;
  for (const auto& mesh : model.meshes)
    for (const auto& prim : mesh.primitives) {
      const auto uv = read_floats(model, prim.attributes.at("TEXCOORD_0"), 2);
      const auto pos = read_floats(model, prim.attributes.at("POSITION"), 3);
      std::vector<std::size_t> idx;
      if (prim.indices >= 0) {
        const auto& ia = model.accessors.at(static_cast<std::size_t>(prim.indices));
        const auto& iv = model.bufferViews.at(static_cast<std::size_t>(ia.bufferView));
        const unsigned char* base =
            model.buffers.at(static_cast<std::size_t>(iv.buffer)).data.data() + iv.byteOffset + ia.byteOffset;
        for (std::size_t k = 0; k < ia.count; ++k) {
          if (ia.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) {
            std::uint16_t v;
            std::memcpy(&v, base + 2 * k, 2);
            idx.push_back(v);
          } else {
            std::uint32_t v;
            std::memcpy(&v, base + 4 * k, 4);
            idx.push_back(v);
          }
        }
      } else {
        for (std::size_t k = 0; k < uv.size(); ++k) idx.push_back(k);
      }
      for (std::size_t k = 0; k + 2 < idx.size(); k += 3) {
        const auto& a = pos[idx[k]];
        const auto& b = pos[idx[k + 1]];
        const auto& c = pos[idx[k + 2]];
        const double e1[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, e2[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
        const double n[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
                             e1[0] * e2[1] - e1[1] * e2[0]};
        if (n[0] == 0 && n[1] == 0 && n[2] == 0) continue;
        Tri t;
        for (int q = 0; q < 3; ++q) {
          t.s[q] = uv[idx[k + static_cast<std::size_t>(q)]][0];
          t.t[q] = uv[idx[k + static_cast<std::size_t>(q)]][1];
        }
        tris.push_back(t);
      }
    }
  return tris;
}

bool inside(const Tri& t, double s, double u) {
  auto edge = [&](int a, int b) { return (t.s[b] - t.s[a]) * (u - t.t[a]) - (t.t[b] - t.t[a]) * (s - t.s[a]); };
  const double e0 = edge(0, 1), e1 = edge(1, 2), e2 = edge(2, 0);
  return (e0 > 0 && e1 > 0 && e2 > 0) || (e0 < 0 && e1 < 0 && e2 < 0);
}

// Texels whose interior holds surface: any of 16 x 16 points strictly inside a triangle.
std::vector<std::uint8_t> rasterise(const std::vector<Tri>& tris, int n) {
  std::vector<std::uint8_t> covered(static_cast<std::size_t>(n * n), 0);
  for (const Tri& t : tris) {
    const double smin = std::min({t.s[0], t.s[1], t.s[2]}), smax = std::max({t.s[0], t.s[1], t.s[2]});
    const double tmin = std::min({t.t[0], t.t[1], t.t[2]}), tmax = std::max({t.t[0], t.t[1], t.t[2]});
    const int i0 = std::max(0, static_cast<int>(std::floor(smin * n))),
              i1 = std::min(n - 1, static_cast<int>(std::floor(smax * n)));
    const int j0 = std::max(0, static_cast<int>(std::floor(tmin * n))),
              j1 = std::min(n - 1, static_cast<int>(std::floor(tmax * n)));
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i)
        for (int k = 0; k < 256 && !covered[static_cast<std::size_t>(j * n + i)]; ++k) {
          const double s = (i + (k % 16 + 0.5) / 16) / n, u = (j + (k / 16 + 0.5) / 16) / n;
          if (inside(t, s, u)) covered[static_cast<std::size_t>(j * n + i)] = 1;
        }
  }
  return covered;
}

// Chebyshev distance in texels to the nearest covered texel (large where none).
std::vector<int> distance_to(const std::vector<std::uint8_t>& covered, int n) {
  std::vector<int> d(covered.size(), 1 << 20);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      if (covered[static_cast<std::size_t>(j * n + i)])
        for (int y = std::max(0, j - 8); y <= std::min(n - 1, j + 8); ++y)
          for (int x = std::max(0, i - 8); x <= std::min(n - 1, i + 8); ++x) {
            int& v = d[static_cast<std::size_t>(y * n + x)];
            v = std::min(v, std::max(std::abs(x - i), std::abs(y - j)));
          }
  return d;
}

void check_coverage(const fs::path& model, const std::string& name, int n, int dilate, bool expect_empty) {
  const fs::path dir = scratch("coverage-" + name);
  const RunResult r = run_bake("texture --model '" + model.string() + "' --shader matte --res " + std::to_string(n) +
                                   " --dilate " + std::to_string(dilate) + " --quiet --out o --arith " + kArith,
                               dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const fs::path tex = dir / "o" / (model.stem().string() + "-matte") / model.stem() / "texture";
  const auto value = io::read_image(tex / "value.exr");
  const auto error = io::read_image(tex / "error.exr");
  const auto stats = nlohmann::json::parse(slurp(tex / "stats.json"));
  const std::vector<Tri> tris = uv_triangles(model);
  ASSERT_FALSE(tris.empty());
  const auto covered = rasterise(tris, n);
  const auto dist = distance_to(covered, n);
  int covered_count = 0, empty = 0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const std::size_t k = static_cast<std::size_t>(j * n + i);
      if (covered[k]) {
        ++covered_count;
        EXPECT_EQ(value.at(i, j, 3), 1.0f) << name << " texel " << i << "," << j << " holds surface but is not baked";
      } else if (dist[k] > dilate + 1) {
        // Beyond the dilation (one texel of slack: a texel that only touches a chart is baked).
        ++empty;
        for (int c = 0; c < 4; ++c) EXPECT_EQ(value.at(i, j, c), 0.0f) << name << " texel " << i << "," << j;
      }
      if (!covered[k] && dist[k] > 1) {
        EXPECT_EQ(error.at(i, j, 0), 0.0f) << name << " texel " << i << "," << j;
      }
    }
  // The baker's own count of chart texels: the interior ones plus at most the ring that touches.
  const long baked_count = stats["texels"]["in_charts"].get<long>();
  EXPECT_GE(baked_count, covered_count);
  long ring = 0;
  for (std::size_t k = 0; k < dist.size(); ++k) ring += dist[k] == 1;
  EXPECT_LE(baked_count, covered_count + ring);
  if (expect_empty) {
    EXPECT_GT(empty, n * n / 20) << name << ": expected texels outside the charts";
  }
  std::printf("%s at %d^2: %d texels hold surface, %ld baked, %d empty beyond the dilation\n", name.c_str(), n,
              covered_count, baked_count, empty);
}

}  // namespace

TEST(Coverage, BoxTexturedFromTheSampleModels) {
  // Its UVs run over [0, 6] x [0, 1]: only the triangles inside the texture's square are baked.
  check_coverage(fs::path(SHADEBAKE_SHARED_DIR) / "gltf-samples/BoxTextured/glTF/BoxTextured.gltf", "BoxTextured", 32,
                 2, false);
}

TEST(Coverage, TeapotMeshWithGuttersAndEmptyAtlasCells) {
  // A real glTF file of the tessellated teapot (32 charts on a 6 x 6 atlas with gutters: four
  // cells and every gutter are outside the charts).
  const fs::path dir = scratch("teapot-mesh");
  surface::GltfWriteOptions o;
  o.name = "teapot";
  surface::write_gltf(surface::make_teapot()->tessellate(6), (dir / "teapot_mesh.gltf").string(), o);
  check_coverage(dir / "teapot_mesh.gltf", "teapot_mesh", 96, 2, true);
}
