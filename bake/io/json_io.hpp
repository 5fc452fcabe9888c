#pragma once
// JSON files: parsing with line/column in errors, atomic writing, and a small checked reader that
// names the place of every problem ("models[1].material.shader: expected a string").
#include <array>
#include <filesystem>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace io {

using Json = nlohmann::json;
using OrderedJson = nlohmann::ordered_json;

// A problem with an input file; what() is one line: "<file>: <where>: <what>".
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Reads and parses a JSON file; syntax errors name the line and column.
Json read_json_file(const std::filesystem::path& path);
// The same, keeping the file's key order.
OrderedJson read_ordered_json_file(const std::filesystem::path& path);
void write_json_atomically(const std::filesystem::path& path, const OrderedJson& json);

// A value inside a document being validated, with its location for messages.
class JsonNode {
 public:
  JsonNode(const Json& value, std::string file, std::string where)
      : value_(&value), file_(std::move(file)), where_(std::move(where)) {}

  const Json& raw() const { return *value_; }
  const std::string& where() const { return where_; }
  [[noreturn]] void fail(const std::string& what) const;

  bool is_object() const { return value_->is_object(); }
  bool has(const char* key) const { return value_->is_object() && value_->contains(key); }
  // Object member; fails when missing.
  JsonNode at(const char* key) const;
  std::optional<JsonNode> find(const char* key) const;
  // Array element i.
  JsonNode operator[](std::size_t i) const;
  std::size_t size() const;

  // Fails unless an object whose keys are all among `known` (keys starting with '_' are comments).
  void require_object(std::initializer_list<const char*> known) const;
  void require_array() const;
  std::string string() const;
  double number() const;         // finite
  std::int64_t integer() const;  // whole number
  bool boolean() const;
  std::array<double, 3> vec3() const;
  std::vector<double> numbers() const;  // a number or an array of numbers

 private:
  const Json* value_;
  std::string file_;
  std::string where_;
};

}  // namespace io
