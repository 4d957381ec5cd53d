# glance-make-demo: writes the demo files of assets/demo (committed beside this tool).
file(GLOB GLANCE_DEMO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(glance-make-demo ${GLANCE_DEMO_SOURCES})
target_link_libraries(glance-make-demo PRIVATE glance_core glance_warnings)
glance_check_headers(glance-make-demo ${CMAKE_CURRENT_SOURCE_DIR})

# tests/core/assets run the generator and compare its output with assets/demo. The test
# target is made after this folder, so hand it the tool's path once everything is defined.
function(glance_demo_wire_tests)
  if(TARGET glance_core_tests)
    target_compile_definitions(glance_core_tests PRIVATE
      GLANCE_MAKE_DEMO="$<TARGET_FILE:glance-make-demo>")
    add_dependencies(glance_core_tests glance-make-demo)
  endif()
endfunction()
cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR} CALL glance_demo_wire_tests)
