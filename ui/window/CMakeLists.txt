# ui/window: the FLTK viewer (main window, viewport, panels) around a ViewerSession (ui/app).
set(DEB_HOST_MULTIARCH ${CMAKE_LIBRARY_ARCHITECTURE})  # Debian's FLTK config expects it
find_package(FLTK CONFIG REQUIRED PATHS /usr/lib/fltk /usr/share/fltk)
find_package(OpenGL REQUIRED COMPONENTS OpenGL GLX)

file(GLOB GLANCE_UI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(glance_ui STATIC ${GLANCE_UI_SOURCES})
target_include_directories(glance_ui PUBLIC ${PROJECT_SOURCE_DIR} ${FLTK_INCLUDE_DIRS})
target_link_libraries(glance_ui PUBLIC glance_app glance_scene_draw glance_core glance_render fltk_gl fltk
                      OpenGL::GL OpenGL::GLX PRIVATE glance_warnings)
# Fallback for finding the bundled demo scene when the executable was moved.
target_compile_definitions(glance_ui PRIVATE GLANCE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
glance_check_headers(glance_ui ${CMAKE_CURRENT_SOURCE_DIR})
