#include "io/svbrdf_files.hpp"

#include <string>
#include <system_error>

#include "io/json_io.hpp"

namespace io {

namespace fs = std::filesystem;

namespace {

Image read_checked(const fs::path& path, int channels, const Image* size_of) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw InputError(path.string() + ": image file not found");
  Image image;
  try {
    image = read_image(path);
  } catch (const std::runtime_error& e) {
    throw InputError(e.what());
  }
  if (image.channels != channels)
    throw InputError(path.string() + ": expected " + std::to_string(channels) + " channels, found " +
                     std::to_string(image.channels));
  if (size_of && (image.width != size_of->width || image.height != size_of->height))
    throw InputError(path.string() + ": size " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                     " differs from diffuse.exr's " + std::to_string(size_of->width) + "x" +
                     std::to_string(size_of->height));
  return image;
}

}  // namespace

SvbrdfPaths SvbrdfPaths::in(const fs::path& folder) {
  return {folder / SvbrdfFiles::diffuse, folder / SvbrdfFiles::specular, folder / SvbrdfFiles::lobe,
          folder / SvbrdfFiles::normal,  folder / SvbrdfFiles::ambient,  folder / SvbrdfFiles::fit_error};
}

SvbrdfImages read_svbrdf_images(const SvbrdfPaths& paths) {
  SvbrdfImages maps;
  maps.diffuse = read_checked(paths.diffuse, 4, nullptr);
  maps.specular = read_checked(paths.specular, 3, &maps.diffuse);
  maps.lobe = read_checked(paths.lobe, 4, &maps.diffuse);  // A: the lobe model (maps of version 2)
  maps.normal = read_checked(paths.normal, 3, &maps.diffuse);
  maps.ambient = read_checked(paths.ambient, 4, &maps.diffuse);
  maps.fit_error = read_checked(paths.fit_error, 1, &maps.diffuse);
  return maps;
}

}  // namespace io
