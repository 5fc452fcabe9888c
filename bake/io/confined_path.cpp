#include "io/confined_path.hpp"

#include <fstream>
#include <iterator>
#include <system_error>

namespace io {

namespace fs = std::filesystem;

namespace {

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// weakly_canonical without exceptions; an error (e.g. a symlink loop) refuses the path.
fs::path resolved(const fs::path& p, const std::string& shown_as) {
  std::error_code ec;
  fs::path r = fs::weakly_canonical(p, ec);
  if (ec) throw ConfinementError("'" + shown_as + "' cannot be resolved: " + ec.message());
  return r;
}

// Element-wise prefix test: "/a/bc" is not inside "/a/b". A trailing empty element (a path
// ending in '/') does not count.
bool is_inside(const fs::path& folder, const fs::path& p) {
  auto f = folder.begin(), f_end = folder.end();
  if (f != f_end && std::prev(f_end)->empty()) --f_end;
  auto q = p.begin();
  for (; f != f_end; ++f, ++q)
    if (q == p.end() || *f != *q) return false;
  return true;
}

}  // namespace

std::string percent_decode(std::string_view uri) {
  std::string out;
  out.reserve(uri.size());
  for (std::size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] == '%' && i + 2 < uri.size()) {
      const int hi = hex_value(uri[i + 1]), lo = hex_value(uri[i + 2]);
      if (hi >= 0 && lo >= 0) {
        out += char(hi * 16 + lo);
        i += 2;
        continue;
      }
    }
    out += uri[i];
  }
  return out;
}

bool is_data_uri(std::string_view uri) { return uri.substr(0, 5) == "data:"; }

fs::path resolve_inside(const fs::path& folder, const std::string& relative, const std::string& shown_as) {
  const fs::path root = resolved(folder, folder.string());
  if (relative.find('\0') != std::string::npos)
    throw ConfinementError("'" + shown_as + "' holds a NUL byte; only files inside the folder '" + root.string() +
                           "' are read");
  const fs::path rel(relative);
  // An absolute name is refused outright rather than re-rooted: its author meant a file elsewhere.
  if (rel.is_absolute() || rel.has_root_name() || rel.has_root_directory())
    throw ConfinementError("'" + shown_as + "' is an absolute path; only files inside the folder '" + root.string() +
                           "' are read");
  // weakly_canonical resolves every symlink in the part that exists and `..` lexically after it,
  // so the test below sees where the open would really land.
  const fs::path target = resolved(root / rel, shown_as);
  if (!is_inside(root, target))
    throw ConfinementError("'" + shown_as + "' resolves to '" + target.string() + "', outside the folder '" +
                           root.string() + "'");
  return target;
}

fs::path resolve_uri(const fs::path& folder, const std::string& uri) {
  return resolve_inside(folder, percent_decode(uri), uri);
}

ConfinedFiles::ConfinedFiles(const fs::path& file) {
  // Absolute but not normalised: `a/../m.gltf` with `a` a symlink is resolved by the file system,
  // as the open would, when folder_ is made canonical below.
  file_ = fs::absolute(file).string();
  // The folder string the way tinygltf's GetBaseDir cuts it, so joined names start with it.
  const std::size_t slash = file_.find_last_of("/\\");
  base_ = slash == std::string::npos ? std::string() : file_.substr(0, slash);
  folder_ = resolved(fs::path(file_).parent_path(), file_);
}

fs::path ConfinedFiles::confine(const std::string& joined) {
  const std::string prefix = base_.empty() || base_.back() == '/' ? base_ : base_ + "/";
  // Not under base(): a library's fallback search (tinygltf also tries "./<uri>", relative to the
  // current directory), which is not the rule; the first try was already judged.
  if (joined.compare(0, prefix.size(), prefix) != 0) return {};
  const std::string relative = joined.substr(prefix.size());
  try {
    return resolve_inside(folder_, relative, relative);
  } catch (const ConfinementError& e) {
    if (first_refusal_.empty()) first_refusal_ = e.what();
    return {};
  }
}

bool ConfinedFiles::exists(const std::string& joined) {
  const fs::path p = confine(joined);
  std::error_code ec;
  return !p.empty() && fs::is_regular_file(p, ec);
}

bool ConfinedFiles::read(const std::string& joined, std::vector<unsigned char>& out, std::string& error) {
  std::error_code ec;
  // The input file itself is the one path read without the rule (the user named it).
  const fs::path p = joined == file_ ? fs::weakly_canonical(joined, ec) : confine(joined);
  if (p.empty() || ec) {
    error = first_refusal_.empty() ? "'" + joined + "' is not inside the folder '" + folder_.string() + "'"
                                   : first_refusal_;
    return false;
  }
  std::ifstream in(p, std::ios::binary);
  if (!in) {
    error = "cannot open '" + p.string() + "'";
    return false;
  }
  opened_.push_back(p);
  out.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  if (in.bad()) {
    error = "cannot read '" + p.string() + "'";
    return false;
  }
  return true;
}

}  // namespace io
