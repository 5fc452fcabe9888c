// Precompiled header of the Vulkan half of the render library. vulkan_raii.hpp is by far the
// heaviest header in the project; only render/*.cpp files see it, through this header.
#pragma once

#include <vulkan/vulkan_raii.hpp>

#include <glm/glm.hpp>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>
