# Tests of every component. Each folder below unit/ and integration/ that has a CMakeLists.txt is
# one test group. Labels: LECOSIM_TEST_LABELS below, described in tests/README.md (the test
# test_labels checks that the labels ctest knows, this list and the README agree).
find_package(GTest REQUIRED)
include(GoogleTest)

set(LECOSIM_TEST_LABELS unit integration bad-input stress setup cases parallel liggghts_fix foam_solver)

# Debian's python with numpy/scipy/matplotlib (the first python3 on PATH may be another one)
find_program(LECOSIM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT LECOSIM_PYTHON)
  message(FATAL_ERROR "/usr/bin/python3 not found: install the Debian packages python3-numpy python3-scipy python3-matplotlib (./lecosim setup does it)")
endif()
set(LECOSIM_TEST_PYLIB ${CMAKE_CURRENT_SOURCE_DIR}/integration/pylib)

# Every test has a timeout, to end a hung run: its own, or these. On the idle 2-core machine the
# longest test takes about 18 s (post_synthetic, fluidized_bed_weight); with the machine shared
# (load 8) the same tests took 136 s and 71 s. GoogleTest cases take seconds at most.
set(LECOSIM_TEST_TIMEOUT 600)
set(LECOSIM_GTEST_TIMEOUT 300)

function(_lecosim_check_labels name)
  foreach(l ${ARGN})
    if(NOT l IN_LIST LECOSIM_TEST_LABELS)
      string(REPLACE ";" ", " _valid "${LECOSIM_TEST_LABELS}")
      message(FATAL_ERROR "test ${name}: unknown label '${l}'; valid labels (tests/CMakeLists.txt, tests/README.md): ${_valid}")
    endif()
  endforeach()
endfunction()

# lecosim_skip_test(NAME REASON [LABELS labels...]): a test that is not built in this configuration
# (a component switched off, a program not found) shows as "Skipped" in ctest's summary, with the
# reason in its output (ctest -V) and in the list printed at the end of the configure step.
function(lecosim_skip_test name reason)
  cmake_parse_arguments(ARG "" "" "LABELS" ${ARGN})
  _lecosim_check_labels(${name} ${ARG_LABELS})
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} -E echo "SKIPPED: ${reason}")
  set_tests_properties(${name} PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED: " LABELS "${ARG_LABELS}")
  set_property(GLOBAL APPEND PROPERTY LECOSIM_SKIPPED_TESTS "${name}: ${reason}")
endfunction()

# The reason a target is missing, for the skip messages.
function(_lecosim_missing_reason target out)
  if(target STREQUAL "lecosimFoam" AND NOT LECOSIM_WITH_OPENFOAM)
    set(_why "needs ${target}, not built (LECOSIM_WITH_OPENFOAM=OFF)")
  elseif(target MATCHES "liggghts" AND NOT LECOSIM_WITH_LIGGGHTS)
    set(_why "needs ${target}, not built (LECOSIM_WITH_LIGGGHTS=OFF)")
  else()
    set(_why "needs ${target}, not built in this configuration")
  endif()
  set(${out} "${_why}" PARENT_SCOPE)
endfunction()

# What every test function starts with: its labels checked, and without its NEEDS target in this
# configuration a skipped test that says why (a macro, so that its return() leaves the caller).
macro(_lecosim_declare_or_skip name)
  _lecosim_check_labels(${name} ${ARG_LABELS})
  if(ARG_NEEDS AND NOT TARGET ${ARG_NEEDS})
    _lecosim_missing_reason(${ARG_NEEDS} _why)
    lecosim_skip_test(${name} "${_why}" LABELS ${ARG_LABELS})
    return()
  endif()
endmacro()

# lecosim_add_gtest(NAME SOURCES... LIBS libs... LABELS labels... [NEEDS target]
#                   [WORKING_DIRECTORY dir]): a GoogleTest executable, its tests discovered.
function(lecosim_add_gtest name)
  cmake_parse_arguments(ARG "" "WORKING_DIRECTORY;NEEDS" "SOURCES;LIBS;LABELS" ${ARGN})
  _lecosim_declare_or_skip(${name})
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
       "if(${name}_TESTS)\n  set_tests_properties(\${${name}_TESTS} PROPERTIES LABELS \"${ARG_LABELS}\" TIMEOUT ${LECOSIM_GTEST_TIMEOUT})\nendif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${_labels_file})
endfunction()

# lecosim_add_python_test(NAME SCRIPT script.py ARGS args... LABELS labels... [NEEDS target]
#                         [TIMEOUT s]): a check script under Debian's python; without the NEEDS
# target in this configuration, a skipped test that says why.
# The scripts find the build (for cases/*/run) through LECOSIM_BUILD.
function(lecosim_add_python_test name)
  cmake_parse_arguments(ARG "" "SCRIPT;NEEDS;TIMEOUT" "ARGS;LABELS" ${ARGN})
  _lecosim_declare_or_skip(${name})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT ${LECOSIM_TEST_TIMEOUT})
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

# The labels ctest knows, the list above and tests/README.md name the same labels.
add_test(NAME test_labels
         COMMAND ${LECOSIM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_labels.py ${CMAKE_CTEST_COMMAND}
                 ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/README.md ${LECOSIM_TEST_LABELS})
set_tests_properties(test_labels PROPERTIES LABELS setup TIMEOUT 60)

get_property(_skipped GLOBAL PROPERTY LECOSIM_SKIPPED_TESTS)
if(_skipped)
  list(LENGTH _skipped _n)
  string(REPLACE ";" "\n  " _list "${_skipped}")
  message(STATUS "${_n} test(s) skipped in this configuration (ctest shows them as Skipped):\n  ${_list}")
endif()
