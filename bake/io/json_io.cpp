#include "io/json_io.hpp"

#include <cmath>
#include <sstream>

#include "io/atomic_file.hpp"

namespace io {

namespace {

template <class J>
J parse_json_file(const std::filesystem::path& path) {
  std::string text;
  try {
    text = read_file(path);
  } catch (const std::exception& e) {
    throw InputError(e.what());
  }
  try {
    return J::parse(text);
  } catch (const typename J::parse_error& e) {
    // Turn the byte offset into a line and column.
    std::size_t line = 1, column = 1;
    for (std::size_t i = 0; i + 1 < e.byte && i < text.size(); ++i) {
      if (text[i] == '\n') {
        ++line;
        column = 1;
      } else {
        ++column;
      }
    }
    std::string what = e.what();
    if (auto p = what.find("syntax error"); p != std::string::npos) what = what.substr(p);
    throw InputError(path.string() + ":" + std::to_string(line) + ":" + std::to_string(column) +
                     ": invalid JSON: " + what);
  } catch (const typename J::exception& e) {
    // The parser also throws out_of_range, for a number beyond double's range such as 1e400
    // (found by fuzz_scene; kept in tests/fuzz/regressions/scene/).
    throw InputError(path.string() + ": invalid JSON: " + e.what());
  }
}

}  // namespace

Json read_json_file(const std::filesystem::path& path) { return parse_json_file<Json>(path); }

OrderedJson read_ordered_json_file(const std::filesystem::path& path) { return parse_json_file<OrderedJson>(path); }

void write_json_atomically(const std::filesystem::path& path, const OrderedJson& json) {
  write_file_atomically(path, json.dump(2) + "\n");
}

void JsonNode::fail(const std::string& what) const {
  throw InputError(file_ + ": " + (where_.empty() ? std::string("(top level)") : where_) + ": " + what);
}

namespace {
std::string join(const std::string& where, const char* key) {
  return where.empty() ? std::string(key) : where + "." + key;
}
const char* type_name(const Json& j) { return j.type_name(); }
}  // namespace

JsonNode JsonNode::at(const char* key) const {
  if (!value_->is_object()) fail("expected an object");
  auto it = value_->find(key);
  if (it == value_->end()) fail(std::string("missing required key '") + key + "'");
  return JsonNode(*it, file_, join(where_, key));
}

std::optional<JsonNode> JsonNode::find(const char* key) const {
  if (!value_->is_object()) fail("expected an object");
  auto it = value_->find(key);
  if (it == value_->end()) return std::nullopt;
  return JsonNode(*it, file_, join(where_, key));
}

JsonNode JsonNode::operator[](std::size_t i) const {
  return JsonNode((*value_)[i], file_, where_ + "[" + std::to_string(i) + "]");
}

std::size_t JsonNode::size() const { return value_->size(); }

void JsonNode::require_object(std::initializer_list<const char*> known) const {
  if (!value_->is_object()) fail(std::string("expected an object, got ") + type_name(*value_));
  for (auto it = value_->begin(); it != value_->end(); ++it) {
    const std::string& key = it.key();
    if (!key.empty() && key[0] == '_') continue;
    bool ok = false;
    for (const char* k : known) ok = ok || key == k;
    if (!ok) {
      std::string list;
      for (const char* k : known) list += (list.empty() ? "" : ", ") + std::string(k);
      JsonNode(*it, file_, join(where_, key.c_str())).fail("unknown key (expected one of: " + list + ")");
    }
  }
}

void JsonNode::require_array() const {
  if (!value_->is_array()) fail(std::string("expected an array, got ") + type_name(*value_));
}

std::string JsonNode::string() const {
  if (!value_->is_string()) fail(std::string("expected a string, got ") + type_name(*value_));
  return value_->get<std::string>();
}

double JsonNode::number() const {
  if (!value_->is_number()) fail(std::string("expected a number, got ") + type_name(*value_));
  const double x = value_->get<double>();
  if (!std::isfinite(x)) fail("expected a finite number");
  return x;
}

std::int64_t JsonNode::integer() const {
  const double x = number();
  if (x != std::floor(x) || std::abs(x) > 9.0e15) fail("expected a whole number, got " + value_->dump());
  return static_cast<std::int64_t>(x);
}

bool JsonNode::boolean() const {
  if (!value_->is_boolean()) fail(std::string("expected true or false, got ") + type_name(*value_));
  return value_->get<bool>();
}

std::array<double, 3> JsonNode::vec3() const {
  if (!value_->is_array() || value_->size() != 3) fail("expected an array of 3 numbers, got " + value_->dump());
  return {(*this)[0].number(), (*this)[1].number(), (*this)[2].number()};
}

std::vector<double> JsonNode::numbers() const {
  if (value_->is_number()) return {number()};
  if (!value_->is_array() || value_->empty()) fail("expected a number or an array of numbers, got " + value_->dump());
  std::vector<double> v;
  for (std::size_t i = 0; i < value_->size(); ++i) v.push_back((*this)[i].number());
  return v;
}

}  // namespace io
