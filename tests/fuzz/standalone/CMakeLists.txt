# libFuzzer build of the loader fuzz targets, configured by scripts/fuzz.sh with clang:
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

find_package(Imath CONFIG REQUIRED)
find_package(ZLIB REQUIRED)
find_package(TBB REQUIRED)  # make_lightfield_seed compresses a light field
find_path(SQUISH_INCLUDE_DIR squish.h REQUIRED)
find_library(SQUISH_LIBRARY squish REQUIRED)

# The loaders' own sources, compiled here (the viewer's manifest reader needs the light-field
# container, the viewer's images and its SVBRDF maps).
add_library(fuzz_loaders STATIC
  ${CMAKE_CURRENT_SOURCE_DIR}/../fuzz_entries.cpp ${CMAKE_CURRENT_SOURCE_DIR}/../lightfield_entry.cpp
  ${ROOT}/bake/surface/gltf_read.cpp
  ${ROOT}/bake/io/scene.cpp ${ROOT}/bake/io/manifest.cpp ${ROOT}/bake/io/json_io.cpp ${ROOT}/bake/io/atomic_file.cpp
  ${ROOT}/bake/io/confined_path.cpp  # the glTF loaders and the viewer's manifest read paths through it
  ${ROOT}/bake/io/svbrdf_files.cpp ${ROOT}/bake/io/image_io.cpp ${ROOT}/bake/io/gltf_checks.cpp
  ${ROOT}/bake/io/gltf_accessors.cpp ${ROOT}/bake/io/temporaries.cpp ${ROOT}/bake/io/write_faults.cpp
  ${ROOT}/bake/lightfield/container.cpp ${ROOT}/bake/lightfield/slab_geometry.cpp
  ${ROOT}/bake/lightfield/block_compression.cpp
  ${ROOT}/render/gltf_model.cpp ${ROOT}/render/image.cpp ${ROOT}/render/view_scene.cpp
  ${ROOT}/render/baked_lightfield.cpp ${ROOT}/render/svbrdf_scene.cpp)
target_include_directories(fuzz_loaders PUBLIC ${ROOT}/bake ${ROOT} ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(fuzz_loaders PUBLIC nlohmann_json::nlohmann_json glm::glm TinyGLTF::TinyGLTF PkgConfig::OIIO
  Imath::Imath ZLIB::ZLIB ${SQUISH_LIBRARY})
target_include_directories(fuzz_loaders PUBLIC ${SQUISH_INCLUDE_DIR})

# One executable per loader entry (fuzz_entries.hpp): fuzz_<target>.
foreach(pair gltf_bake:load_gltf_bake gltf_viewer:load_gltf_viewer scene:load_scene manifest_bake:load_manifest_bake
        manifest_viewer:load_manifest_viewer lightfield:load_light_field)
  string(REPLACE ":" ";" pair ${pair})
  list(GET pair 0 t)
  list(GET pair 1 entry)
  add_executable(fuzz_${t} ${CMAKE_CURRENT_SOURCE_DIR}/../fuzz_target.cpp)
  target_compile_definitions(fuzz_${t} PRIVATE SHADEBAKE_FUZZ_ENTRY=${entry})
  target_link_libraries(fuzz_${t} PRIVATE fuzz_loaders)
  target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
endforeach()

add_executable(make_lightfield_seed ${CMAKE_CURRENT_SOURCE_DIR}/../make_lightfield_seed.cpp
  ${ROOT}/bake/lightfield/compress_lightfield.cpp)
target_link_libraries(make_lightfield_seed PRIVATE fuzz_loaders TBB::tbb)
target_link_options(make_lightfield_seed PRIVATE -fsanitize=fuzzer-no-link)
