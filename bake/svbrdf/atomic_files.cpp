#include "svbrdf/atomic_files.hpp"

#include <OpenImageIO/imageio.h>

#include <fstream>
#include <stdexcept>
#include <system_error>

#include <unistd.h>

namespace svbrdf {

namespace fs = std::filesystem;

AtomicFileSet::~AtomicFileSet() {
  if (committed_) return;
  for (const Entry &e : entries_) {
    std::error_code ignored;
    fs::remove(e.temporary, ignored);
  }
}

fs::path AtomicFileSet::stage(const fs::path &final_path) {
  if (committed_) throw std::logic_error("AtomicFileSet: already committed");
  fs::path folder = final_path.parent_path();
  if (!folder.empty()) {
    std::error_code ec;
    fs::create_directories(folder, ec);
    if (ec) throw std::runtime_error("cannot create folder " + folder.string() + ": " + ec.message());
  }
  fs::path temporary = final_path;
  temporary.replace_filename(final_path.stem().string() + ".tmp" + std::to_string(::getpid()) + "-" +
                             std::to_string(entries_.size()) + final_path.extension().string());
  entries_.push_back({temporary, final_path});
  return temporary;
}

void AtomicFileSet::commit() {
  for (const Entry &e : entries_) {
    std::error_code ec;
    if (!fs::exists(e.temporary, ec))
      throw std::runtime_error("staged file " + e.temporary.string() + " was never written");
  }
  for (const Entry &e : entries_) {
    std::error_code ec;
    fs::rename(e.temporary, e.final_path, ec);
    if (ec) throw std::runtime_error("cannot rename " + e.temporary.string() + " to " +
                                     e.final_path.string() + ": " + ec.message());
  }
  committed_ = true;
}

namespace {

void write_image(const fs::path &path, const OIIO::ImageSpec &spec, OIIO::TypeDesc type,
                 const void *pixels) {
  auto out = OIIO::ImageOutput::create(path.string());
  if (!out) throw std::runtime_error("cannot write " + path.string() + ": " + OIIO::geterror());
  if (!out->open(path.string(), spec) || !out->write_image(type, pixels) || !out->close())
    throw std::runtime_error("cannot write " + path.string() + ": " + out->geterror());
}

}  // namespace

void write_float_image(const fs::path &path, int width, int height,
                       const std::vector<std::string> &channel_names, std::span<const float> pixels) {
  int channels = static_cast<int>(channel_names.size());
  if (width < 1 || height < 1 || channels < 1 ||
      pixels.size() != static_cast<size_t>(width) * static_cast<size_t>(height) * channels)
    throw std::invalid_argument("write_float_image: size mismatch for " + path.string());
  OIIO::ImageSpec spec(width, height, channels, OIIO::TypeDesc::FLOAT);
  spec.channelnames = channel_names;
  spec.alpha_channel = -1;
  for (int c = 0; c < channels; ++c)
    if (channel_names[c] == "A") spec.alpha_channel = c;
  spec.attribute("compression", "zip");
  write_image(path, spec, OIIO::TypeDesc::FLOAT, pixels.data());
}

void write_u8_image(const fs::path &path, int width, int height, int channels,
                    std::span<const std::uint8_t> pixels) {
  if (width < 1 || height < 1 || channels < 1 || channels > 4 ||
      pixels.size() != static_cast<size_t>(width) * static_cast<size_t>(height) * channels)
    throw std::invalid_argument("write_u8_image: size mismatch for " + path.string());
  OIIO::ImageSpec spec(width, height, channels, OIIO::TypeDesc::UINT8);
  // The pixels are straight (unassociated) alpha, as PNG and glTF store them: without this OIIO
  // would take them as premultiplied and divide by alpha on writing.
  spec.attribute("oiio:UnassociatedAlpha", 1);
  write_image(path, spec, OIIO::TypeDesc::UINT8, pixels.data());
}

void write_text(const fs::path &path, const std::string &text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

FloatImage read_float_image(const fs::path &path) {
  auto in = OIIO::ImageInput::open(path.string());
  if (!in) throw std::runtime_error("cannot read " + path.string() + ": " + OIIO::geterror());
  const OIIO::ImageSpec &spec = in->spec();
  FloatImage image;
  image.width = spec.width;
  image.height = spec.height;
  image.channel_names = spec.channelnames;
  image.pixels.resize(static_cast<size_t>(spec.width) * spec.height * spec.nchannels);
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, image.pixels.data()))
    throw std::runtime_error("cannot read " + path.string() + ": " + in->geterror());
  in->close();
  return image;
}

}  // namespace svbrdf
