#pragma once
// The one rule for paths that an input file names (a glTF buffer or image URI, ...): the path is
// resolved relative to the folder of the file that names it (percent-decoding, `..`, symlinks) and
// refused unless the result stays inside that folder. An input may be untrusted (a model from
// elsewhere); without the rule `../`, `%2E%2E/`, `/etc/passwd` or a symlink pointing out of the
// folder would make bake or the viewer read any file the user can read.
// std only, so that bake and the viewer (render_scene) link the same implementation.
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace io {

// A named path that leaves its folder; the message names the path as written and the folder.
class ConfinementError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// RFC 3986 percent-decoding (%2E -> '.'); a '%' not followed by two hex digits stays as it is.
std::string percent_decode(std::string_view uri);

// True for `data:` URIs (embedded bytes: nothing is opened, so nothing to confine).
bool is_data_uri(std::string_view uri);

// Resolves `relative` (already decoded) against `folder` and returns the canonical path (symlinks
// resolved for the part that exists). Throws ConfinementError naming `shown_as` and the folder
// when `relative` is absolute, holds a NUL byte, or resolves outside `folder`.
std::filesystem::path resolve_inside(const std::filesystem::path& folder, const std::string& relative,
                                     const std::string& shown_as);

// resolve_inside for a URI as written in a file: percent-decoded first.
std::filesystem::path resolve_uri(const std::filesystem::path& folder, const std::string& uri);

// The reads one loader makes for one input file: the file itself, then only paths inside its
// folder. Loaders whose library joins paths itself (tinygltf joins "<base>/<decoded uri>") hand
// the joined strings to exists() and read(); a refusal is recorded (first_refusal()) so the loader
// can report it even where the library only warns (tinygltf, for a missing image).
class ConfinedFiles {
 public:
  explicit ConfinedFiles(const std::filesystem::path& file);

  // The absolute path of the input file, to hand to the library (so that every path it joins
  // starts with base()).
  const std::string& file() const { return file_; }
  // The folder string the library joins names to: the parent of file(), as written.
  const std::string& base() const { return base_; }
  // The canonical folder everything must stay inside.
  const std::filesystem::path& folder() const { return folder_; }

  // Whether `joined` names a regular file inside the folder (false, and a refusal recorded, when
  // it leaves the folder; false without a refusal for a path not under base(), e.g. tinygltf's
  // second try relative to the current directory, which is not the folder of the naming file).
  bool exists(const std::string& joined);
  // Reads `joined` (the input file itself, or a path inside the folder) into `out`.
  bool read(const std::string& joined, std::vector<unsigned char>& out, std::string& error);

  // Every file actually opened, canonical, in order (tests check them all against folder()).
  const std::vector<std::filesystem::path>& opened() const { return opened_; }
  // The first refusal's message ("" when none): names the path as written and the folder.
  const std::string& first_refusal() const { return first_refusal_; }

 private:
  // The confined canonical path for `joined`, or empty (refusal recorded when it leaves).
  std::filesystem::path confine(const std::string& joined);

  std::string file_;
  std::string base_;
  std::filesystem::path folder_;
  std::vector<std::filesystem::path> opened_;
  std::string first_refusal_;
};

}  // namespace io
