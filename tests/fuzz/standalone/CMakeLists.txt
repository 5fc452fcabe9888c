# libFuzzer build of the loader fuzz targets (issue 7), configured by scripts/fuzz.sh with clang:
#   cmake -S tests/fuzz/standalone -B build/fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++-14
# A project of its own, so that only the loaders' sources are compiled (instrumented, with ASan and
# UBSan), not the whole of shadebake. The targets call the same loader functions as bake and the
# viewer; the regression replay (tests/fuzz/CMakeLists.txt) runs their kept inputs in the main build.
cmake_minimum_required(VERSION 3.25)
project(shadebake_fuzz LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "fuzz targets need clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++-14")
endif()

get_filename_component(ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../../.. ABSOLUTE)
find_package(PkgConfig REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(glm REQUIRED)
find_package(TinyGLTF REQUIRED)
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)

set(SANITIZE -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g -O1)
add_compile_options(${SANITIZE} -fsanitize=fuzzer-no-link -ffp-contract=off)
add_link_options(-fsanitize=address,undefined)

# The loaders' own sources, compiled here.
add_library(fuzz_loaders STATIC
  ${CMAKE_CURRENT_SOURCE_DIR}/../fuzz_entries.cpp
  ${ROOT}/bake/surface/gltf_read.cpp
  ${ROOT}/bake/io/scene.cpp ${ROOT}/bake/io/json_io.cpp ${ROOT}/bake/io/atomic_file.cpp
  ${ROOT}/bake/io/confined_path.cpp  # the glTF loaders read URIs through it
  ${ROOT}/render/gltf_model.cpp ${ROOT}/render/image.cpp)
target_include_directories(fuzz_loaders PUBLIC ${ROOT}/bake ${ROOT} ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(fuzz_loaders PUBLIC nlohmann_json::nlohmann_json glm::glm TinyGLTF::TinyGLTF PkgConfig::OIIO)

foreach(t gltf scene)
  add_executable(fuzz_${t} ${CMAKE_CURRENT_SOURCE_DIR}/../fuzz_${t}.cpp)
  target_link_libraries(fuzz_${t} PRIVATE fuzz_loaders)
  target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
endforeach()

# The light-field container (bake/lightfield, from the lightfield branch): only where it exists.
if(EXISTS ${ROOT}/bake/lightfield/container.cpp)
  find_package(Imath CONFIG REQUIRED)
  find_package(ZLIB REQUIRED)
  add_library(fuzz_lightfield_format STATIC
    ${CMAKE_CURRENT_SOURCE_DIR}/../lightfield_entry.cpp
    ${ROOT}/bake/lightfield/container.cpp ${ROOT}/bake/lightfield/slab_geometry.cpp)
  target_include_directories(fuzz_lightfield_format PUBLIC ${ROOT}/bake ${CMAKE_CURRENT_SOURCE_DIR}/..)
  target_link_libraries(fuzz_lightfield_format PUBLIC nlohmann_json::nlohmann_json glm::glm Imath::Imath ZLIB::ZLIB)
  add_executable(fuzz_lightfield ${CMAKE_CURRENT_SOURCE_DIR}/../fuzz_lightfield.cpp)
  target_link_libraries(fuzz_lightfield PRIVATE fuzz_lightfield_format)
  target_link_options(fuzz_lightfield PRIVATE -fsanitize=fuzzer)
  add_executable(make_lightfield_seed ${CMAKE_CURRENT_SOURCE_DIR}/../make_lightfield_seed.cpp)
  target_link_libraries(make_lightfield_seed PRIVATE fuzz_lightfield_format)
  target_link_options(make_lightfield_seed PRIVATE -fsanitize=fuzzer-no-link)
endif()
