# Renderer tests: pure math (camera, meshes) and pixel checks under OSMesa (no display needed).
find_package(PNG REQUIRED)
file(GLOB GLANCE_RENDER_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/render/*.cpp)
add_executable(glance_render_tests ${GLANCE_RENDER_TEST_SOURCES})
target_link_libraries(glance_render_tests PRIVATE glance_offscreen glance_render PNG::PNG
                      glance_warnings GTest::gtest_main)
target_compile_definitions(glance_render_tests PRIVATE
  GLANCE_SHARED_DIR="${GLANCE_SHARED_DIR}"
  GLANCE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(glance_render_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# The FLTK viewer's tests, when they exist.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/window/CMakeLists.txt)
  add_subdirectory(window)
endif()
