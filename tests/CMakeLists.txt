# Tests of every component. Each folder below unit/ and integration/ that has a CMakeLists.txt is
# one test group; labels (set in each group): unit, integration, regression, validation, bad-input, stress.
find_package(GTest REQUIRED)
include(GoogleTest)

# lecosim_add_gtest(NAME SOURCES... LIBS libs... LABELS labels...)
function(lecosim_add_gtest name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main)
  gtest_discover_tests(${name} PROPERTIES LABELS "${ARG_LABELS}" DISCOVERY_TIMEOUT 60)
endfunction()

# Debian's python with numpy/scipy/matplotlib (the first python3 on PATH may be another one)
find_program(LECOSIM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT LECOSIM_PYTHON)
  message(FATAL_ERROR "/usr/bin/python3 not found: install the Debian packages python3-numpy python3-scipy python3-matplotlib (./lecosim setup does it)")
endif()
set(LECOSIM_TEST_PYLIB ${CMAKE_CURRENT_SOURCE_DIR}/integration/pylib)

file(GLOB _groups LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/* ${CMAKE_CURRENT_SOURCE_DIR}/integration/*)
list(SORT _groups)
foreach(g ${_groups})
  if(EXISTS ${g}/CMakeLists.txt)
    add_subdirectory(${g})
  endif()
endforeach()
