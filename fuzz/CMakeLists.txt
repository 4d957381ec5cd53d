# One libFuzzer target per reader (asf, amc, environment, scene) and per round trip
# (amc_roundtrip, environment_roundtrip): <name>_fuzz.cpp defines LLVMFuzzerTestOneInput.
# - GLANCE_FUZZ=ON (clang): fuzz_<name>, a fuzzer over glance_core_fuzz, and the
#   ctest entry fuzz_<name> (label `fuzz`) that runs it for FUZZ_SECONDS (30 s) on seeds copied
#   from the bundled files and regressions/<name>/ (run_fuzz.sh); any finding fails it.
# - The normal build: fuzz_replay_<name>, the same source linked with replay_main.cpp instead
#   of libFuzzer, and the test fuzz_replay_<name> that runs every file of regressions/<name>/
#   and every seed through it once.
set(GLANCE_DEMO_ASF ${PROJECT_SOURCE_DIR}/assets/demo/glance-demo.asf)
file(GLOB demo_asf CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/assets/demo/*.asf)
file(GLOB demo_amc CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/assets/demo/*.amc)
file(GLOB demo_environment CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/assets/demo/*.environment)
file(GLOB demo_scene CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/assets/demo/*.scene)
set(test_environment ${PROJECT_SOURCE_DIR}/tests/pinned/walk-objects.environment
    ${PROJECT_SOURCE_DIR}/tests/bench/data/five-moving-objects.environment
    ${PROJECT_SOURCE_DIR}/tests/core/io/data/directives.environment)

if(GLANCE_FUZZ)
  # What the readers and writers need of glance_core, compiled with the fuzzer's
  # instrumentation (the top-level CMakeLists.txt): formats, kinematics, motion, utilities and
  # the scene placement, but not batch_pose.cpp (batch forward kinematics, written with GCC's
  # vector builtins, which no reader uses).
  file(GLOB fuzz_core_sources CONFIGURE_DEPENDS
       ${PROJECT_SOURCE_DIR}/core/io/*.cpp ${PROJECT_SOURCE_DIR}/core/kinematics/*.cpp
       ${PROJECT_SOURCE_DIR}/core/motion/*.cpp ${PROJECT_SOURCE_DIR}/core/util/*.cpp)
  list(FILTER fuzz_core_sources EXCLUDE REGEX "/batch_pose\\.cpp$")
  add_library(glance_core_fuzz STATIC ${fuzz_core_sources}
              ${PROJECT_SOURCE_DIR}/core/scene/scene_placement.cpp)
  target_include_directories(glance_core_fuzz PUBLIC ${PROJECT_SOURCE_DIR})
  find_package(Threads REQUIRED)
  target_link_libraries(glance_core_fuzz PUBLIC glm::glm Threads::Threads PRIVATE glance_warnings)
  set(core glance_core_fuzz)
  add_custom_target(glance_fuzz)
else()
  set(core glance_core)
endif()

# glance_fuzz_target(<name> [SOURCES <more sources>...] SEEDS <seed>...)
function(glance_fuzz_target name)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "" "" "SOURCES;SEEDS")
  set(seeds ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name} ${ARG_SEEDS})
  set(sources ${name}_fuzz.cpp ${ARG_SOURCES})
  if(GLANCE_FUZZ)
    set(target fuzz_${name})
    add_executable(${target} ${sources})
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
    add_dependencies(glance_fuzz ${target})
    add_test(NAME ${target}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.sh $<TARGET_FILE:${target}>
                     ${CMAKE_CURRENT_BINARY_DIR}/runs/${name} ${seeds})
    set_tests_properties(${target} PROPERTIES LABELS fuzz TIMEOUT 900)
  else()
    set(target fuzz_replay_${name})
    add_executable(${target} ${sources} replay_main.cpp)
    add_test(NAME ${target} COMMAND ${target} ${seeds})
  endif()
  target_link_libraries(${target} PRIVATE ${core} glance_warnings)
  target_compile_definitions(${target} PRIVATE GLANCE_DEMO_ASF="${GLANCE_DEMO_ASF}")
endfunction()

glance_fuzz_target(asf SEEDS ${demo_asf})
glance_fuzz_target(amc SOURCES demo_skeleton.cpp SEEDS ${demo_amc})
glance_fuzz_target(amc_roundtrip SOURCES demo_skeleton.cpp SEEDS ${demo_amc})
glance_fuzz_target(environment SEEDS ${demo_environment} ${test_environment})
glance_fuzz_target(environment_roundtrip SEEDS ${demo_environment} ${test_environment})
glance_fuzz_target(scene SEEDS ${demo_scene})

if(NOT GLANCE_FUZZ)
  glance_check_headers(fuzz_replay_asf ${CMAKE_CURRENT_SOURCE_DIR})
endif()
