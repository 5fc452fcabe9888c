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

# Shared test inputs (read-only: gltf-samples/, itf1788/), normally ../shared beside the checkout.
# A clone elsewhere finds them through $SHADEBAKE_SHARED_DIR or the project machines' /work/shared.
set(_shared_dir "")
foreach(candidate "$ENV{SHADEBAKE_SHARED_DIR}" "${CMAKE_SOURCE_DIR}/../shared" "${CMAKE_SOURCE_DIR}/shared"
                  "/work/shared")
  if(candidate AND EXISTS "${candidate}/gltf-samples")
    get_filename_component(_shared_dir "${candidate}" ABSOLUTE)
    break()
  endif()
endforeach()
if(NOT _shared_dir)
  message(WARNING "shared test inputs (gltf-samples/, itf1788/) not found: the tests that read them "
                  "will fail. Set SHADEBAKE_SHARED_DIR.")
  set(_shared_dir "${CMAKE_SOURCE_DIR}/../shared")
endif()
set(SHADEBAKE_SHARED_DIR "${_shared_dir}" CACHE PATH "Folder holding gltf-samples/ and itf1788/")
