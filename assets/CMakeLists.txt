# The demo generator (made by the project); its output is committed beside it.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/generator/CMakeLists.txt)
  add_subdirectory(generator)
endif()
