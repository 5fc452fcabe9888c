cmake_minimum_required(VERSION 3.25)
project(shadebake VERSION 0.1 LANGUAGES CXX)

# Procedural shaders sampled offline with affine arithmetic (bake) and shown in real time (viewer).
# Each folder adds its own targets; see README.md (Architecture) for what lives where.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SHADEBAKE_BUILD_TESTS "Build tests and benchmarks" ON)
option(SHADEBAKE_BUILD_RENDER "Build the Vulkan renderer and the viewer" ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(Dependencies)
include(ProjectOptions)

# The modules, in dependency order.
set(SHADEBAKE_MODULES
  bake/aa bake/shading bake/shaders bake/surface bake/io bake/sample
  bake/lightfield bake/svbrdf bake)
if(SHADEBAKE_BUILD_RENDER)
  list(APPEND SHADEBAKE_MODULES glsl render app)
endif()
foreach(module IN LISTS SHADEBAKE_MODULES)
  add_subdirectory(${module})
endforeach()

if(SHADEBAKE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
