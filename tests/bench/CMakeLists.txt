# glance-bench: Google Benchmark figures quoted in README.md.
find_package(benchmark REQUIRED)
file(GLOB GLANCE_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(glance-bench ${GLANCE_BENCH_SOURCES})
target_link_libraries(glance-bench PRIVATE glance_core glance_warnings benchmark::benchmark benchmark::benchmark_main)
target_compile_definitions(glance-bench PRIVATE GLANCE_SHARED_DIR="${GLANCE_SHARED_DIR}" GLANCE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
