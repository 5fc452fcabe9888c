# Every third-party package comes from Debian 12 (scripts/setup.sh installs them).
# Quirks are recorded in README.md (Build notes).
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)

find_package(glm REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 QUIET)              # header-only; falls back to the include path below
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
find_package(TinyGLTF REQUIRED)

# OpenImageIO's CMake config names absent paths on Debian 12: use pkg-config instead.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)

# Test references: Boost.Multiprecision with MPFR.
find_package(Boost 1.74 REQUIRED)
find_library(MPFR_LIBRARY mpfr REQUIRED)
find_library(GMP_LIBRARY gmp REQUIRED)
add_library(mpfr_reference INTERFACE)
target_link_libraries(mpfr_reference INTERFACE Boost::boost ${MPFR_LIBRARY} ${GMP_LIBRARY})

if(SHADEBAKE_BUILD_RENDER)
  find_package(Vulkan REQUIRED COMPONENTS glslangValidator)
  find_package(glslang REQUIRED)       # needs Threads first
  find_package(glfw3 REQUIRED)
  pkg_check_modules(IMGUI IMPORTED_TARGET imgui)
endif()

if(SHADEBAKE_BUILD_TESTS)
  find_package(GTest REQUIRED)
  find_package(benchmark QUIET)
  include(GoogleTest)
endif()
