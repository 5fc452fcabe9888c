# Warnings and floating-point rules shared by every target of the project.
add_library(project_options INTERFACE)
target_compile_options(project_options INTERFACE
  -Wall -Wextra -Wpedantic -Wno-unused-parameter
  # Rigorous bounds assume each operation is rounded once: no fused multiply-add contraction,
  # and never -ffast-math.
  -ffp-contract=off)

# The debug preset builds with AddressSanitizer and UndefinedBehaviorSanitizer.
option(SHADEBAKE_SANITIZE "Build with ASan and UBSan" OFF)
if(SHADEBAKE_SANITIZE)
  target_compile_options(project_options INTERFACE
    -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(project_options INTERFACE -fsanitize=address,undefined)
endif()

# Shared test inputs (read-only, beside the checkout).
set(SHADEBAKE_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared" CACHE PATH
    "Folder holding gltf-samples/ and itf1788/")
