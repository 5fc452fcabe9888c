// The one error type for bad input (missing files, malformed glTF, missing textures, bad manifests).
// Its message is a single line that names the file and what is wrong with it; the viewer prints it
// and exits with a non-zero status.
#pragma once

#include <stdexcept>
#include <string>

namespace render {

class LoadError : public std::runtime_error {
 public:
  explicit LoadError(const std::string& message) : std::runtime_error(one_line(message)) {}

  // Folds multi-line library messages (tinygltf, OIIO) into one line.
  static std::string one_line(std::string s) {
    for (char& c : s)
      if (c == '\n' || c == '\r') c = ' ';
    while (!s.empty() && s.back() == ' ') s.pop_back();
    return s;
  }
};

}  // namespace render
