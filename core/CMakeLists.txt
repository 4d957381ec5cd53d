# glance_core: formats, kinematics, attention, gaze. Standard library and GLM only.
file(GLOB_RECURSE GLANCE_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(glance_core STATIC ${GLANCE_CORE_SOURCES})
target_include_directories(glance_core PUBLIC ${PROJECT_SOURCE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(glance_core PUBLIC glm::glm Threads::Threads PRIVATE glance_warnings)
glance_check_headers(glance_core ${CMAKE_CURRENT_SOURCE_DIR})
