# GLSL compiled to SPIR-V at build time by glslang (glslangValidator), so a shader error fails the
# build. Each variant becomes a C header with a uint32_t array (glslangValidator --vn), and the
# library `glsl` looks them up by name: glsl::spirv("texture_translucent.frag") (the tests' compute
# checks: glsl_checks, glsl::check_spirv).

set(GLSL_INCLUDE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/include)
file(GLOB GLSL_INCLUDES CONFIGURE_DEPENDS ${GLSL_INCLUDE_DIR}/*.glsl ${GLSL_INCLUDE_DIR}/*.inc)
set(GLSL_OUT ${CMAKE_CURRENT_BINARY_DIR}/spirv)
file(MAKE_DIRECTORY ${GLSL_OUT})

# Sizes the GLSL and the renderer's C++ share, defined once here: every GLSL variant is compiled
# with them as macros, and the renderer reads the same values from the generated
# glsl/shared_constants.hpp (shared_constants.hpp.in), so the two cannot fall out of step.
set(SHADEBAKE_SVBRDF_MAX_LIGHTS 8)      # distant and point lights of the BRDF mode
set(SHADEBAKE_SVBRDF_MAX_INSTANCES 64)  # instances of one object in the BRDF mode
set(SHADEBAKE_MAX_OIT_LAYERS 16)        # translucent fragments kept per pixel (k-buffer slots)
set(GLSL_SHARED_DEFINES SVBRDF_MAX_LIGHTS=${SHADEBAKE_SVBRDF_MAX_LIGHTS}
                        SVBRDF_MAX_INSTANCES=${SHADEBAKE_SVBRDF_MAX_INSTANCES}
                        MAX_OIT_LAYERS=${SHADEBAKE_MAX_OIT_LAYERS})
configure_file(shared_constants.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/glsl/shared_constants.hpp @ONLY)

# Two tables: the viewer's shaders (library `glsl`, glsl::spirv) and the compute shaders that
# only tests run to check GLSL code against its C++ twin (library `glsl_checks`,
# glsl::check_spirv), so the viewer does not carry the latter.
set(GLSL_TABLE PRODUCT)
# shadebake_glsl(<variant name> <source> [defines...]): into the table named by GLSL_TABLE.
function(shadebake_glsl variant source)
  string(MAKE_C_IDENTIFIER "spirv_${variant}" symbol)
  set(header ${GLSL_OUT}/${symbol}.h)
  set(defines "")
  foreach(d IN LISTS GLSL_SHARED_DEFINES ARGN)
    list(APPEND defines "-D${d}")
  endforeach()
  add_custom_command(
    OUTPUT ${header}
    COMMAND Vulkan::glslangValidator -V --target-env vulkan1.3 -I${GLSL_INCLUDE_DIR} ${defines}
            --vn ${symbol} -o ${header} ${CMAKE_CURRENT_SOURCE_DIR}/${source}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${source} ${GLSL_INCLUDES}
    COMMENT "glslang: ${source} -> ${variant}"
    VERBATIM)
  set(t ${GLSL_TABLE})
  set(GLSL_${t}_HEADERS ${GLSL_${t}_HEADERS} ${header} PARENT_SCOPE)
  set(GLSL_${t}_INCLUDES "${GLSL_${t}_INCLUDES}#include \"${symbol}.h\"\n" PARENT_SCOPE)
  set(GLSL_${t}_ENTRIES "${GLSL_${t}_ENTRIES}    {\"${variant}\", {${symbol}, sizeof(${symbol}) / sizeof(std::uint32_t)}},\n" PARENT_SCOPE)
endfunction()

shadebake_glsl(mesh.vert mesh.vert)
shadebake_glsl(texture_opaque.frag texture.frag)
shadebake_glsl(texture_translucent.frag texture.frag TRANSLUCENT)
shadebake_glsl(texture_solid.frag texture.frag SOLID)
shadebake_glsl(texture_overlay_opaque.frag texture.frag OVERLAY)
shadebake_glsl(texture_overlay_solid.frag texture.frag OVERLAY SOLID)
shadebake_glsl(texture_overlay_translucent.frag texture.frag OVERLAY TRANSLUCENT)
shadebake_glsl(gltf_opaque.frag gltf.frag)
shadebake_glsl(gltf_translucent.frag gltf.frag TRANSLUCENT)
shadebake_glsl(lightfield.vert lightfield.vert)
shadebake_glsl(lightfield_opaque.frag lightfield.frag)
shadebake_glsl(lightfield_overlay_opaque.frag lightfield.frag OVERLAY)
shadebake_glsl(svbrdf.vert svbrdf.vert)
shadebake_glsl(svbrdf_opaque.frag svbrdf.frag)
shadebake_glsl(svbrdf_translucent.frag svbrdf.frag TRANSLUCENT)
shadebake_glsl(composite.vert composite.vert)
shadebake_glsl(composite_opaque.frag composite.frag)
shadebake_glsl(composite_translucent.frag composite.frag TRANSLUCENT)

set(GLSL_TABLE CHECKS)
shadebake_glsl(lightfield_probe.comp lightfield_probe.comp)
shadebake_glsl(svbrdf_ward_test.comp svbrdf_ward_test.comp)
shadebake_glsl(svbrdf_renderman_test.comp svbrdf_ward_test.comp RENDERMAN)

# spirv_table.cpp.in reads GLSL_FUNCTION, GLSL_TABLE_INCLUDES and GLSL_TABLE_ENTRIES.
set(GLSL_FUNCTION spirv)
set(GLSL_TABLE_INCLUDES "${GLSL_PRODUCT_INCLUDES}")
set(GLSL_TABLE_ENTRIES "${GLSL_PRODUCT_ENTRIES}")
configure_file(spirv_table.cpp.in ${GLSL_OUT}/spirv_table.cpp @ONLY)
set(GLSL_FUNCTION check_spirv)
set(GLSL_TABLE_INCLUDES "${GLSL_CHECKS_INCLUDES}")
set(GLSL_TABLE_ENTRIES "${GLSL_CHECKS_ENTRIES}")
configure_file(spirv_table.cpp.in ${GLSL_OUT}/check_spirv_table.cpp @ONLY)

add_library(glsl STATIC ${GLSL_OUT}/spirv_table.cpp ${GLSL_PRODUCT_HEADERS})
target_include_directories(glsl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/.. ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_include_directories(glsl PRIVATE ${GLSL_OUT})
target_link_libraries(glsl PRIVATE project_options)

# Not linked to `glsl`: it only shares glsl/spirv.hpp.
add_library(glsl_checks STATIC ${GLSL_OUT}/check_spirv_table.cpp ${GLSL_CHECKS_HEADERS})
target_include_directories(glsl_checks PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/.. PRIVATE ${GLSL_OUT})
target_link_libraries(glsl_checks PRIVATE project_options)
