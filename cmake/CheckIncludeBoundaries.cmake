# Checks the include boundaries between the two programs' halves (run as a script):
#   cmake -DROOT=<source tree> -P cmake/CheckIncludeBoundaries.cmake
# * render/ and app/ (the viewer) may not include the bake's number types, shading, sampling or
#   shaders (aa/, shading/, sample/, shaders/): the viewer reads what the bake wrote, through the
#   format libraries, and never evaluates a shader.
# * bake/ may not include Vulkan, the renderer, GLFW or Dear ImGui: the bake runs on machines
#   without a GPU stack.
# Prints every violation as file:line: the include, then fails; exits 0 when there are none.
if(NOT ROOT)
  message(FATAL_ERROR "CheckIncludeBoundaries: pass -DROOT=<source tree>")
endif()

set(viewer_forbidden "^[ \t]*#[ \t]*include[ \t]*[<\"](aa|shading|sample|shaders)/")
set(bake_forbidden "^[ \t]*#[ \t]*include[ \t]*[<\"](vulkan/|vulkan_|render/|GLFW/|imgui)")

set(violations 0)
function(check_folder folder pattern)
  file(GLOB_RECURSE files LIST_DIRECTORIES false
       "${ROOT}/${folder}/*.cpp" "${ROOT}/${folder}/*.hpp" "${ROOT}/${folder}/*.h" "${ROOT}/${folder}/*.cc")
  list(SORT files)
  foreach(f IN LISTS files)
    file(STRINGS "${f}" lines)
    set(n 0)
    foreach(line IN LISTS lines)
      math(EXPR n "${n} + 1")
      if(line MATCHES "${pattern}")
        file(RELATIVE_PATH rel "${ROOT}" "${f}")
        message(STATUS "include boundary violation: ${rel}:${n}: ${line}")
        math(EXPR violations "${violations} + 1")
      endif()
    endforeach()
  endforeach()
  set(violations ${violations} PARENT_SCOPE)
endfunction()

check_folder(render "${viewer_forbidden}")
check_folder(app "${viewer_forbidden}")
check_folder(bake "${bake_forbidden}")

if(violations GREATER 0)
  message(FATAL_ERROR "${violations} include boundary violations (see cmake/CheckIncludeBoundaries.cmake)")
endif()
message(STATUS "include boundaries hold under ${ROOT}")
