// Precompiled header of the Vulkan half of the render library. vulkan_raii.hpp is by far the
// heaviest header in the project; only render/*.cpp files (and the tests' render hooks, which
// reach into the renderer) see it, through this header.
#pragma once

// Structs without constructors, so that they are built with designated initialisers; defined for
// the whole library in render/CMakeLists.txt, which must agree with every file that includes it.
#ifndef VULKAN_HPP_NO_CONSTRUCTORS
#error "render/ is compiled with VULKAN_HPP_NO_CONSTRUCTORS (render/CMakeLists.txt)"
#endif
#include <vulkan/vulkan_raii.hpp>

#include <glm/glm.hpp>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>
