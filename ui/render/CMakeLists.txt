# ui/render: the GL 3.3 core renderer (no FLTK), and OSMesa offscreen rendering on top of it.
find_package(OpenGL REQUIRED)
find_package(PNG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_program(GLANCE_GLAD_EXECUTABLE glad REQUIRED DOC "glad 2 generator (Debian python3-glad)")

# glad: a GL 3.3 core loader generated at build time. --reproducible uses the specs bundled with
# python3-glad (no network); no extensions, so the loader stays small. Functions are loaded through
# a caller-supplied proc-address function, so the same code serves GLX windows and OSMesa.
set(GLANCE_GLAD_DIR ${CMAKE_CURRENT_BINARY_DIR}/glad)
add_custom_command(
  OUTPUT ${GLANCE_GLAD_DIR}/src/gl.c ${GLANCE_GLAD_DIR}/include/glad/gl.h
         ${GLANCE_GLAD_DIR}/include/KHR/khrplatform.h
  COMMAND ${GLANCE_GLAD_EXECUTABLE} --quiet --api gl:core=3.3 --extensions= --reproducible
          --out-path ${GLANCE_GLAD_DIR} c
  COMMENT "Generating the glad GL 3.3 core loader"
  VERBATIM)
add_library(glance_glad STATIC ${GLANCE_GLAD_DIR}/src/gl.c)
target_include_directories(glance_glad PUBLIC ${GLANCE_GLAD_DIR}/include)
set_target_properties(glance_glad PROPERTIES POSITION_INDEPENDENT_CODE ON)

# Shaders: every shaders/*.vert, *.frag and *.glsl (shared functions, compiled as a second
# source string) becomes a string constant in a generated .cpp/.h pair,
# regenerated whenever a shader (or the embedding script) changes.
file(GLOB GLANCE_SHADER_FILES CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/shaders/*.vert ${PROJECT_SOURCE_DIR}/shaders/*.frag
     ${PROJECT_SOURCE_DIR}/shaders/*.glsl)
set(GLANCE_SHADER_OUT ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_custom_command(
  OUTPUT ${GLANCE_SHADER_OUT}/shader_sources.cpp ${GLANCE_SHADER_OUT}/shader_sources.h
  COMMAND ${CMAKE_COMMAND} -DOUT_DIR=${GLANCE_SHADER_OUT} "-DSHADERS=${GLANCE_SHADER_FILES}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  DEPENDS ${GLANCE_SHADER_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  COMMENT "Embedding shaders"
  VERBATIM)

file(GLOB GLANCE_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(glance_render STATIC ${GLANCE_RENDER_SOURCES} ${GLANCE_SHADER_OUT}/shader_sources.cpp)
target_include_directories(glance_render PUBLIC ${PROJECT_SOURCE_DIR}
                           PRIVATE ${GLANCE_SHADER_OUT})
# GL headers only: functions come through glad, so neither libGL nor libOpenGL is linked here
# (the window links its own GL; offscreen gets GL from OSMesa).
target_include_directories(glance_render SYSTEM PUBLIC ${OPENGL_INCLUDE_DIR})
target_link_libraries(glance_render PUBLIC glm::glm glance_glad PRIVATE glance_warnings)
glance_check_headers(glance_render ${CMAKE_CURRENT_SOURCE_DIR} EXCLUDE offscreen)

file(GLOB GLANCE_OFFSCREEN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/offscreen/*.cpp)
add_library(glance_offscreen STATIC ${GLANCE_OFFSCREEN_SOURCES})
# OSMesa's headers only: the library is opened at run time (see osmesa_context.cpp).
target_include_directories(glance_offscreen SYSTEM PRIVATE ${OSMESA_INCLUDE_DIRS})
target_link_libraries(glance_offscreen PUBLIC glance_render PRIVATE glance_core PNG::PNG ${CMAKE_DL_LIBS}
                      glance_warnings)
glance_check_headers(glance_offscreen ${CMAKE_CURRENT_SOURCE_DIR}/offscreen)
