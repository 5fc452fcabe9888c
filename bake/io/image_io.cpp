#include "io/image_io.hpp"

#include <OpenImageIO/imageio.h>

#include <stdexcept>
#include <string>

#include "io/atomic_file.hpp"

namespace io {

namespace {

void write_with_oiio(const std::filesystem::path& path, OIIO::ImageSpec spec, const void* pixels) {
  AtomicFile file(path);
  auto out = OIIO::ImageOutput::create(file.temporary().string());
  if (!out) throw std::runtime_error("cannot write " + path.string() + ": " + OIIO::geterror());
  if (!out->open(file.temporary().string(), spec) || !out->write_image(spec.format, pixels)) {
    const std::string err = out->geterror();
    out->close();
    throw std::runtime_error("cannot write " + path.string() + ": " + err);
  }
  if (!out->close()) throw std::runtime_error("cannot write " + path.string() + ": " + out->geterror());
  out.reset();
  file.commit();
}

}  // namespace

void write_exr(const std::filesystem::path& path, const Image& image) {
  OIIO::ImageSpec spec(image.width, image.height, image.channels, OIIO::TypeDesc::FLOAT);
  if (image.channels == 1) spec.channelnames = {"Y"};
  if (image.channels == 4) spec.alpha_channel = 3;
  spec.attribute("compression", "zip");
  spec.attribute("oiio:ColorSpace", "Linear");
  // A fixed date instead of the writer's clock: the same bake gives the same bytes, whenever and
  // wherever it runs (a fanned-out bake is compared with one run here, file by file).
  spec.attribute("DateTime", "1970:01:01 00:00:00");
  write_with_oiio(path, spec, image.pixels.data());
}

void write_png(const std::filesystem::path& path, const Image8& image) {
  write_png(path, image.width, image.height, image.channels, image.pixels);
}

void write_png(const std::filesystem::path& path, int width, int height, int channels,
               std::span<const std::uint8_t> pixels) {
  if (width <= 0 || height <= 0 || channels <= 0 || pixels.size() != std::size_t(width) * height * channels)
    throw std::runtime_error("cannot write " + path.string() + ": image size does not match its pixel data");
  OIIO::ImageSpec spec(width, height, channels, OIIO::TypeDesc::UINT8);
  if (channels == 4) spec.alpha_channel = 3;
  spec.attribute("oiio:ColorSpace", "sRGB");
  // The alpha is straight: tell the writer not to un-premultiply it again.
  spec.attribute("oiio:UnassociatedAlpha", 1);
  write_with_oiio(path, spec, pixels.data());
}

Image read_image(const std::filesystem::path& path, bool raw_alpha) {
  OIIO::ImageSpec config;
  if (raw_alpha) config.attribute("oiio:UnassociatedAlpha", 1);
  auto in = OIIO::ImageInput::open(path.string(), &config);
  if (!in) throw std::runtime_error("cannot read " + path.string() + ": " + OIIO::geterror());
  const OIIO::ImageSpec& spec = in->spec();
  if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0)
    throw std::runtime_error("cannot read " + path.string() + ": image has no pixels");
  Image image(spec.width, spec.height, spec.nchannels);
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, image.pixels.data()))
    throw std::runtime_error("cannot read " + path.string() + ": " + in->geterror());
  in->close();
  return image;
}

}  // namespace io
