# Benchmarks: programs that report figures (Google Benchmark); never part of the pass/fail suite.
file(GLOB _groups LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT _groups)
foreach(g ${_groups})
  if(IS_DIRECTORY ${g} AND EXISTS ${g}/CMakeLists.txt)
    add_subdirectory(${g})
  endif()
endforeach()
