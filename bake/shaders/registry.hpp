#pragma once
// The shader registry: every shader by name, and materials built from a name plus a JSON object
// of parameters. Besides each shader's own parameters every material accepts "Cs" (colour, a
// number or [r, g, b]) and "Os" (opacity, a number). Unknown shader or parameter names, wrong
// types and invalid values throw std::invalid_argument with a one-line message.
#include <span>
#include <string_view>

#include <nlohmann/json.hpp>

#include "shaders/material.hpp"

namespace shaders {

std::span<const ShaderInfo> all_shaders();
const ShaderInfo* find_shader(std::string_view name);  // nullptr when unknown

Material make_material(std::string_view shader, const nlohmann::json& params = nlohmann::json::object(),
                       const shading::Transform& shader_from_world = shading::Transform::identity());

// A shader-space transform from JSON: 12 numbers (3x4, row-major) or 16 numbers (4x4, row-major,
// last row 0 0 0 1). Throws std::invalid_argument otherwise.
shading::Transform transform_from_json(const nlohmann::json& j);

}  // namespace shaders
