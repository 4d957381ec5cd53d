# Real clients of the glTF export: the Khronos glTF-Validator (node, installed by
# `make test-deps BUILD=<build folder>` into <build folder>/npm) and Blender. A missing client
# fails its test, saying what is missing; nothing is skipped.
find_program(GLANCE_NODE NAMES node nodejs)
find_program(GLANCE_BLENDER blender)
set(GLANCE_NODE_MODULES ${CMAKE_BINARY_DIR}/npm/node_modules)
set(GLANCE_EXPORT_TESTS ${CMAKE_CURRENT_LIST_DIR})

if(GLANCE_NODE)
  add_test(NAME gltf_validator
           COMMAND ${GLANCE_EXPORT_TESTS}/gltf_validate.sh $<TARGET_FILE:glance-cli>
                   ${PROJECT_SOURCE_DIR} ${GLANCE_SHARED_DIR} ${GLANCE_NODE} ${GLANCE_NODE_MODULES})
else()
  add_test(NAME gltf_validator
           COMMAND sh -c "echo 'FAIL: node is missing (make test-deps installs it)'; exit 1")
endif()
set_tests_properties(gltf_validator PROPERTIES TIMEOUT 300)

if(GLANCE_BLENDER)
  add_test(NAME gltf_blender
           COMMAND ${GLANCE_EXPORT_TESTS}/gltf_blender.sh $<TARGET_FILE:glance-cli>
                   ${PROJECT_SOURCE_DIR} ${GLANCE_SHARED_DIR} ${GLANCE_BLENDER})
else()
  add_test(NAME gltf_blender
           COMMAND sh -c "echo 'FAIL: blender is missing (make test-deps installs it)'; exit 1")
endif()
set_tests_properties(gltf_blender PROPERTIES TIMEOUT 300)
