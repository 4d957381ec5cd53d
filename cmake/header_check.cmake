# Header self-containment: every header must compile on its own, so a header that leans on an
# include its includers happen to make before it fails the build instead of a later includer.
#
#   glance_check_headers(<target> <folder> [EXCLUDE <subfolder>...])
#
# Covers each *.h under <folder> (recursively), which must hold #pragma once (checked here, at
# configure time).
# - A header whose own .cpp (same folder and name, a source of <target>) opens with an include
#   of it, before any other preprocessor line, is already compiled alone by every build: that
#   .cpp is its check, at no cost.
# - Every other header gets a generated .cpp in the build tree that includes only that header,
#   twice (a #pragma once that does not work then fails too). They are compiled, never linked,
#   as the OBJECT library <target>_header_check, which is part of `all`. A library <target> is
#   linked, so its headers see what a user of the library sees (its public include directories,
#   definitions and dependencies); an executable cannot be linked, so the check takes its
#   include directories, definitions and link libraries as they stand: call this after its
#   target_link_libraries.
# EXCLUDE drops subfolders of <folder> that belong to another target.
function(glance_check_headers target folder)
  cmake_parse_arguments(PARSE_ARGV 2 ARG "" "" "EXCLUDE")
  if(ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "glance_check_headers: unexpected arguments ${ARG_UNPARSED_ARGUMENTS}")
  endif()
  cmake_path(ABSOLUTE_PATH folder NORMALIZE)

  file(GLOB_RECURSE headers CONFIGURE_DEPENDS ${folder}/*.h)
  foreach(sub IN LISTS ARG_EXCLUDE)
    set(excluded ${folder}/${sub})
    cmake_path(NORMAL_PATH excluded)
    foreach(header IN LISTS headers)
      cmake_path(IS_PREFIX excluded ${header} NORMALIZE inside)
      if(inside)
        list(REMOVE_ITEM headers ${header})
      endif()
    endforeach()
  endforeach()
  if(NOT headers)
    message(FATAL_ERROR "glance_check_headers: no headers under ${folder}")
  endif()

  get_target_property(target_dir ${target} SOURCE_DIR)
  get_target_property(target_sources ${target} SOURCES)
  set(own_sources "")
  foreach(source IN LISTS target_sources)
    cmake_path(ABSOLUTE_PATH source BASE_DIRECTORY ${target_dir} NORMALIZE)
    list(APPEND own_sources ${source})
  endforeach()

  set(check ${target}_header_check)
  set(out_dir ${CMAKE_CURRENT_BINARY_DIR}/${check})
  set(sources "")
  foreach(header IN LISTS headers)
    file(STRINGS ${header} pragma REGEX "^[ \t]*#[ \t]*pragma[ \t]+once")
    if(NOT pragma)
      message(FATAL_ERROR "${header}: no #pragma once")
    endif()
    # Included as the project's sources include it: by its path from the repository root.
    cmake_path(RELATIVE_PATH header BASE_DIRECTORY ${PROJECT_SOURCE_DIR} OUTPUT_VARIABLE rel)
    cmake_path(GET header FILENAME file_name)
    cmake_path(REPLACE_EXTENSION header LAST_ONLY .cpp OUTPUT_VARIABLE own_cpp)
    if(own_cpp IN_LIST own_sources)
      file(STRINGS ${own_cpp} directives REGEX "^[ \t]*#" LIMIT_COUNT 1)
      if(directives STREQUAL "#include \"${rel}\"" OR
         directives STREQUAL "#include \"${file_name}\"")
        continue()
      endif()
    endif()
    cmake_path(RELATIVE_PATH header BASE_DIRECTORY ${folder} OUTPUT_VARIABLE name)
    set(source ${out_dir}/${name}.cpp)
    # file(CONFIGURE) rewrites only on change, so reconfiguring recompiles nothing.
    file(CONFIGURE OUTPUT ${source} CONTENT "#include \"${rel}\"\n#include \"${rel}\"\n"
         @ONLY)
    list(APPEND sources ${source})
  endforeach()
  # A header removed from the source tree, or now checked by its own .cpp, leaves no check.
  file(GLOB_RECURSE stale ${out_dir}/*.cpp)
  if(sources)
    list(REMOVE_ITEM stale ${sources})
  endif()
  if(stale)
    file(REMOVE ${stale})
  endif()
  if(NOT sources)
    return()
  endif()

  add_library(${check} OBJECT ${sources})
  target_include_directories(${check} PRIVATE ${PROJECT_SOURCE_DIR})
  get_target_property(type ${target} TYPE)
  if(type STREQUAL "EXECUTABLE")
    foreach(property INCLUDE_DIRECTORIES COMPILE_DEFINITIONS LINK_LIBRARIES)
      get_target_property(${property} ${target} ${property})
      if(NOT ${property})
        set(${property} "")
      endif()
    endforeach()
    target_include_directories(${check} PRIVATE ${INCLUDE_DIRECTORIES})
    target_compile_definitions(${check} PRIVATE ${COMPILE_DEFINITIONS})
    target_link_libraries(${check} PRIVATE ${LINK_LIBRARIES})
  else()
    target_link_libraries(${check} PRIVATE ${target})
  endif()
  target_link_libraries(${check} PRIVATE glance_warnings)
endfunction()
