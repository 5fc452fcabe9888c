#pragma once
// The BRDF maps as files: what `bake svbrdf` writes into an object's svbrdf/ folder, and the one
// reader that both the bake (round trips, tests) and the viewer use, with one set of checks.
#include <filesystem>

#include "io/image_io.hpp"

namespace io {

// The file names inside the svbrdf/ folder.
struct SvbrdfFiles {
  static constexpr const char* diffuse = "diffuse.exr";
  static constexpr const char* specular = "specular.exr";
  static constexpr const char* lobe = "lobe.exr";
  static constexpr const char* normal = "normal.exr";
  static constexpr const char* ambient = "ambient.exr";
  static constexpr const char* fit_error = "fit_error.exr";
  static constexpr const char* stats = "stats.json";
};

// Where the six maps are: in one folder as the bake writes them, or wherever a manifest names them.
struct SvbrdfPaths {
  std::filesystem::path diffuse, specular, lobe, normal, ambient, fit_error;
  static SvbrdfPaths in(const std::filesystem::path& folder);
};

// The maps as stored: diffuse RGBA (A: 1 = a fitted texel), specular RGB, lobe RGBA (alpha_t,
// alpha_b, tangent angle, lobe model), normal RGB, ambient RGBA (A: opacity), fit error Y.
struct SvbrdfImages {
  Image diffuse, specular, lobe, normal, ambient, fit_error;
};

// Reads the six maps and checks that each is a file with its channel count (4, 3, 4, 3, 4, 1) and
// that all have diffuse's size. Throws InputError with a one-line message naming the file.
SvbrdfImages read_svbrdf_images(const SvbrdfPaths& paths);

}  // namespace io
