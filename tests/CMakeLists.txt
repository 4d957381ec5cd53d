find_package(GTest REQUIRED)
include(GoogleTest)

# Real data lives beside the project, never inside it.
get_filename_component(GLANCE_SHARED_DIR ${PROJECT_SOURCE_DIR}/../shared ABSOLUTE)

file(GLOB_RECURSE GLANCE_CORE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp)
# glance-cli's heap warm-up is tested in process (tests/core/util/heap_warmup_test.cpp).
add_executable(glance_core_tests ${GLANCE_CORE_TEST_SOURCES}
               ${PROJECT_SOURCE_DIR}/app/cli/heap_warmup.cpp)
target_link_libraries(glance_core_tests PRIVATE glance_core glance_warnings GTest::gtest_main)
target_compile_definitions(glance_core_tests PRIVATE
  GLANCE_SHARED_DIR="${GLANCE_SHARED_DIR}"
  GLANCE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  GLANCE_CLI="$<TARGET_FILE:glance-cli>")
add_dependencies(glance_core_tests glance-cli)
# Real clients of the exports; a missing one makes its tests fail, never skip.
find_program(GLANCE_BLENDER_EXECUTABLE blender)
if(NOT GLANCE_BLENDER_EXECUTABLE)
  set(GLANCE_BLENDER_EXECUTABLE "")
endif()
target_compile_definitions(glance_core_tests PRIVATE
  GLANCE_BLENDER="${GLANCE_BLENDER_EXECUTABLE}")
glance_check_headers(glance_core_tests ${CMAKE_CURRENT_SOURCE_DIR}/core)
gtest_discover_tests(glance_core_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

if(GLANCE_BUILD_UI AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/ui/CMakeLists.txt)
  add_subdirectory(app)
  add_subdirectory(ui)
endif()

# The bytes of glance-cli's outputs, pinned (tests/pinned/outputs.sha256).
add_test(NAME pinned_outputs
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/pinned/pinned_outputs.sh $<TARGET_FILE:glance-cli>
                 ${PROJECT_SOURCE_DIR} ${GLANCE_SHARED_DIR})
set_tests_properties(pinned_outputs PROPERTIES TIMEOUT 300)
# SIGKILLs during exports leave every output old or new and no temporary after the next run.
add_test(NAME augment_kill
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/core/io/kill_test.sh $<TARGET_FILE:glance-cli>
                 ${PROJECT_SOURCE_DIR} ${GLANCE_SHARED_DIR})
set_tests_properties(augment_kill PROPERTIES TIMEOUT 300)
# The same bytes on every CPU: every SIMD level, and glibc without its FMA code.
add_test(NAME same_bytes_every_level
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/core/kinematics/same_bytes_every_level.sh
                 $<TARGET_FILE:glance-cli> ${GLANCE_SHARED_DIR})
set_tests_properties(same_bytes_every_level PROPERTIES TIMEOUT 300)
add_test(NAME no_libm_transcendentals
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/core/util/no_libm_transcendentals.sh
                 ${PROJECT_SOURCE_DIR})
# glance-cli under Valgrind's memcheck (the default build targets baseline x86-64, which
# Valgrind runs): `ctest -L memcheck`.
add_test(NAME memcheck_cli
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/memcheck/memcheck.sh $<TARGET_FILE:glance-cli>
                 ${PROJECT_SOURCE_DIR} ${GLANCE_SHARED_DIR})
set_tests_properties(memcheck_cli PROPERTIES LABELS memcheck TIMEOUT 900)
include(export/gltf.cmake)
if(GLANCE_BUILD_BENCH)
  add_subdirectory(bench)
endif()
# Long clips: a 200,000-frame AMC made from a real one (tests/scale/make_long_clip.py, in a
# temporary folder) through augment, at the MB/s of the source clip and in at most 3x the
# file's size of memory, and a background-loaded viewer session on it in at most 3x too.
if(TARGET glance_app)
  add_executable(glance_long_session scale/long_session.cpp)
  target_link_libraries(glance_long_session PRIVATE glance_app glance_warnings)
  find_package(Python3 COMPONENTS Interpreter REQUIRED)
  set(GLANCE_LONG_CLIP_ARGS ${CMAKE_CURRENT_SOURCE_DIR}/scale/long_clip_scale.py
      $<TARGET_FILE:glance-cli> $<TARGET_FILE:glance_long_session> ${GLANCE_SHARED_DIR})
  add_test(NAME long_clip_scale COMMAND ${Python3_EXECUTABLE} ${GLANCE_LONG_CLIP_ARGS})
  # Alone: other tests running beside it would disturb its timings and its memory.
  set_tests_properties(long_clip_scale PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE LABELS scale)
endif()
