# ui/scene: the scene builder -- loaded scene + frame + gaze parameters -> render::DrawList.
# No FLTK and no GL calls, so the viewer, glance-cli render and GL-free tests share it. It
# links glance_render only for the DrawList/OrbitCamera types and the camera math.
file(GLOB GLANCE_SCENE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(glance_scene_draw STATIC ${GLANCE_SCENE_SOURCES})
target_include_directories(glance_scene_draw PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(glance_scene_draw PUBLIC glance_core glance_render PRIVATE glance_warnings)
glance_check_headers(glance_scene_draw ${CMAKE_CURRENT_SOURCE_DIR})
