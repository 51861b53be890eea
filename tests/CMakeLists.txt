# Tests of every component. Each folder below unit/ and integration/ that has a CMakeLists.txt is
# one test group; labels (set in each group): unit, integration, regression, validation, bad-input, stress.
find_package(GTest REQUIRED)
include(GoogleTest)

# lecosim_add_gtest(NAME SOURCES... LIBS libs... LABELS labels... [WORKING_DIRECTORY dir])
function(lecosim_add_gtest name)
  cmake_parse_arguments(ARG "" "WORKING_DIRECTORY" "SOURCES;LIBS;LABELS" ${ARGN})
  if(NOT ARG_WORKING_DIRECTORY)
    set(ARG_WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main)
  # gtest_discover_tests(PROPERTIES LABELS a;b) keeps only the first label (CMake 3.25 flattens the
  # list), so the labels are set by a file ctest includes after the discovered tests.
  gtest_discover_tests(${name} TEST_LIST ${name}_TESTS DISCOVERY_TIMEOUT 60
                       WORKING_DIRECTORY ${ARG_WORKING_DIRECTORY})
  set(_labels_file ${CMAKE_CURRENT_BINARY_DIR}/${name}_labels.cmake)
  file(WRITE ${_labels_file}
       "if(${name}_TESTS)\n  set_tests_properties(\${${name}_TESTS} PROPERTIES LABELS \"${ARG_LABELS}\")\nendif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${_labels_file})
endfunction()

# Debian's python with numpy/scipy/matplotlib (the first python3 on PATH may be another one)
find_program(LECOSIM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT LECOSIM_PYTHON)
  message(FATAL_ERROR "/usr/bin/python3 not found: install the Debian packages python3-numpy python3-scipy python3-matplotlib (./lecosim setup does it)")
endif()
set(LECOSIM_TEST_PYLIB ${CMAKE_CURRENT_SOURCE_DIR}/integration/pylib)

# lecosim_add_python_test(NAME SCRIPT script.py ARGS args... LABELS labels... [NEEDS target]
#                         [TIMEOUT s]): a check script under Debian's python, run when NEEDS is built.
# The scripts find the build (for cases/*/run) through LECOSIM_BUILD.
function(lecosim_add_python_test name)
  cmake_parse_arguments(ARG "" "SCRIPT;NEEDS;TIMEOUT" "ARGS;LABELS" ${ARGN})
  if(ARG_NEEDS AND NOT TARGET ${ARG_NEEDS})
    return()
  endif()
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 600)
  endif()
  add_test(NAME ${name} COMMAND ${LECOSIM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/${ARG_SCRIPT} ${ARG_ARGS})
  set_tests_properties(${name} PROPERTIES LABELS "${ARG_LABELS}" TIMEOUT ${ARG_TIMEOUT}
                       ENVIRONMENT "LECOSIM_BUILD=${CMAKE_BINARY_DIR}")
endfunction()

file(GLOB _groups LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/* ${CMAKE_CURRENT_SOURCE_DIR}/integration/*)
list(SORT _groups)
foreach(g ${_groups})
  if(EXISTS ${g}/CMakeLists.txt)
    add_subdirectory(${g})
  endif()
endforeach()
