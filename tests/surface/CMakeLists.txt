shadebake_test(surface_test SOURCES surface_test.cpp LIBS shaders surface mpfr_reference)
shadebake_test(surface_gltf_test SOURCES gltf_test.cpp LIBS shaders surface mpfr_reference)
shadebake_test(surface_patch_block_test SOURCES patch_block_test.cpp LIBS surface mpfr_reference)
shadebake_test(surface_patch_block_stress SOURCES patch_block_test.cpp LIBS surface mpfr_reference LABELS stress TIMEOUT 3000)
target_compile_definitions(surface_patch_block_stress PRIVATE BLOCK_TRIAL_SCALE=100)
# The noise, normalize and Bezier blocks fed with full forms (buffer bounds, K = 8..32).
shadebake_test(surface_full_forms_blocks_test SOURCES full_forms_blocks_test.cpp LIBS surface mpfr_reference)
# bake's glTF reader confined to the model's folder (cases shared with the viewer's loader).
shadebake_test(surface_gltf_confinement_test SOURCES gltf_confinement_test.cpp LIBS surface)
