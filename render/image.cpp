#include "render/image.hpp"

#include "render/load_error.hpp"

#include "io/image_io.hpp"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <system_error>

namespace render {
namespace {

// Converts whatever channel layout the file has into `channels` channels.
Image to_channels(const std::vector<float>& data, int width, int height, int file_channels, int channels) {
  Image out{width, height, channels, {}};
  out.pixels.resize(std::size_t(width) * height * channels);
  for (std::size_t i = 0; i < std::size_t(width) * height; ++i) {
    const float* src = &data[i * file_channels];
    float* dst = &out.pixels[i * channels];
    for (int c = 0; c < channels; ++c) {
      float v;
      if (channels == 1)
        v = src[0];
      else if (c < 3)
        v = file_channels >= 3 ? src[c] : src[0];  // grey is replicated
      else
        v = file_channels >= 4 ? src[3] : file_channels == 2 ? src[1] : 1.0f;  // no alpha: opaque
      dst[c] = v;
    }
  }
  return out;
}

Image read_with(OIIO::ImageInput& in, const std::string& name, int channels) {
  const OIIO::ImageSpec& spec = in.spec();
  if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0) throw LoadError(name + ": image has no pixels");
  std::vector<float> data(std::size_t(spec.width) * spec.height * spec.nchannels);
  if (!in.read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, data.data()))
    throw LoadError(name + ": cannot decode image: " + in.geterror());
  return to_channels(data, spec.width, spec.height, spec.nchannels, channels);
}

// OIIO associates (premultiplies) alpha of PNGs on read unless told not to; glTF colour textures
// and previews store straight alpha and the renderer wants them as stored.
OIIO::ImageSpec read_config() {
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  return config;
}

}  // namespace

Image with_channels(const io::Image& image, int channels) {
  return to_channels(image.pixels, image.width, image.height, image.channels, channels);
}

Image read_image(const std::filesystem::path& path, int channels) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw LoadError(path.string() + ": image file not found");
  try {
    return with_channels(io::read_image(path), channels);  // straight alpha, as stored
  } catch (const std::runtime_error& e) {
    throw LoadError(e.what());
  }
}

Image decode_image(std::span<const unsigned char> bytes, const std::string& name, int channels) {
  // OIIO picks the decoder from the file name; give it one that matches the bytes' signature.
  std::string hint;
  if (bytes.size() >= 8 && bytes[0] == 0x89 && bytes[1] == 'P' && bytes[2] == 'N' && bytes[3] == 'G')
    hint = "image.png";
  else if (bytes.size() >= 3 && bytes[0] == 0xFF && bytes[1] == 0xD8 && bytes[2] == 0xFF)
    hint = "image.jpg";
  else
    throw LoadError(name + ": unsupported or corrupt image data (neither PNG nor JPEG)");
  OIIO::Filesystem::IOMemReader reader(bytes.data(), bytes.size());
  OIIO::ImageSpec config = read_config();
  // The reader is named in the configuration too: some OIIO 2.4 readers look for it only there.
  void* proxy = &reader;
  config.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxy);
  auto in = OIIO::ImageInput::open(hint, &config, &reader);
  if (!in) throw LoadError(name + ": cannot decode image: " + OIIO::geterror());
  return read_with(*in, name, channels);
}

void write_png_srgb(const std::filesystem::path& path, const Image& rgba_linear) {
  std::vector<std::uint8_t> bytes(std::size_t(rgba_linear.width) * rgba_linear.height * 4);
  for (std::size_t i = 0; i < std::size_t(rgba_linear.width) * rgba_linear.height; ++i)
    for (int c = 0; c < 4; ++c) {
      float v = c < rgba_linear.channels ? rgba_linear.pixels[i * rgba_linear.channels + c] : 1.0f;
      if (c < 3 && rgba_linear.channels >= 3) v = linear_to_srgb(v);
      if (rgba_linear.channels == 1 && c < 3) v = linear_to_srgb(rgba_linear.pixels[i]);
      bytes[i * 4 + c] = std::uint8_t(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
    }
  io::write_png(path, rgba_linear.width, rgba_linear.height, 4, bytes);
}

float srgb_to_linear(float e) { return e <= 0.04045f ? e / 12.92f : std::pow((e + 0.055f) / 1.055f, 2.4f); }

float linear_to_srgb(float l) { return l <= 0.0031308f ? 12.92f * l : 1.055f * std::pow(l, 1.0f / 2.4f) - 0.055f; }

std::vector<Image> build_mip_chain(const Image& base, ColorEncoding encoding) {
  const bool srgb = encoding == ColorEncoding::Srgb;
  auto is_colour = [&](int c) { return srgb && c < 3; };
  std::vector<Image> levels{base};
  // Work on linear values; keep the previous linear level to avoid re-decoding.
  Image linear = base;
  if (srgb)
    for (std::size_t i = 0; i < linear.pixels.size(); ++i)
      if (is_colour(int(i % linear.channels))) linear.pixels[i] = srgb_to_linear(linear.pixels[i]);
  while (linear.width > 1 || linear.height > 1) {
    Image next{std::max(1, linear.width / 2), std::max(1, linear.height / 2), linear.channels, {}};
    next.pixels.resize(std::size_t(next.width) * next.height * next.channels);
    for (int y = 0; y < next.height; ++y) {
      const int y0 = std::min(2 * y, linear.height - 1), y1 = std::min(2 * y + 1, linear.height - 1);
      for (int x = 0; x < next.width; ++x) {
        const int x0 = std::min(2 * x, linear.width - 1), x1 = std::min(2 * x + 1, linear.width - 1);
        for (int c = 0; c < next.channels; ++c)
          next.at(x, y, c) =
              0.25f * (linear.at(x0, y0, c) + linear.at(x1, y0, c) + linear.at(x0, y1, c) + linear.at(x1, y1, c));
      }
    }
    Image stored = next;
    if (srgb)
      for (std::size_t i = 0; i < stored.pixels.size(); ++i)
        if (is_colour(int(i % stored.channels))) stored.pixels[i] = linear_to_srgb(stored.pixels[i]);
    levels.push_back(std::move(stored));
    linear = std::move(next);
  }
  return levels;
}

}  // namespace render
