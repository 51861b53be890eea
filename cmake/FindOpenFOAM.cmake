# FindOpenFOAM: Debian's OpenFOAM v1912 binaries (package openfoam) plus the C++ headers that
# ./lecosim setup takes from Debian's source package of the same version (the binary ships none).
#
# Input:   OPENFOAM_SOURCE_DIR  the prepared src/ tree with lnInclude folders
#                               (default: <build>/_deps/openfoam/src, where scripts/setup.sh puts it)
# Defines: OpenFOAM::OpenFOAM, OpenFOAM::finiteVolume, OpenFOAM::meshTools  (imported targets)
#          OPENFOAM_VERSION, OPENFOAM_BLOCKMESH, OPENFOAM_PROJECT_DIR
#          openfoam_add_application(<name> SOURCES ... [LIBS ...])
set(OPENFOAM_SOURCE_DIR "${CMAKE_BINARY_DIR}/_deps/openfoam/src" CACHE PATH
    "OpenFOAM v1912 src/ tree with lnInclude folders (prepared by scripts/setup.sh)")
set(OPENFOAM_PROJECT_DIR /usr/share/openfoam CACHE PATH "WM_PROJECT_DIR of the Debian OpenFOAM")

set(_of_hint "Run ./lecosim setup (it installs the Debian package openfoam and prepares the headers from Debian's source package), or point -DOPENFOAM_SOURCE_DIR at a prepared src/ tree.")

find_library(OPENFOAM_LIBRARY NAMES OpenFOAM PATHS /usr/lib NO_DEFAULT_PATH)
find_library(OPENFOAM_FINITEVOLUME_LIBRARY NAMES finiteVolume PATHS /usr/lib NO_DEFAULT_PATH)
find_library(OPENFOAM_MESHTOOLS_LIBRARY NAMES meshTools PATHS /usr/lib NO_DEFAULT_PATH)
# Two libPstream.so exist: the dummy one in /usr/lib and the Open MPI one. A coupled run needs MPI.
find_library(OPENFOAM_PSTREAM_LIBRARY NAMES Pstream PATHS /usr/lib/openmpi-system NO_DEFAULT_PATH)
find_program(OPENFOAM_BLOCKMESH blockMesh PATHS /usr/bin NO_DEFAULT_PATH)

# The version the installed binaries were built from, and the version of the prepared headers.
find_program(_of_dpkg dpkg-query)
if(_of_dpkg)
  execute_process(COMMAND ${_of_dpkg} -W "-f=\${source:Version}" openfoam
    OUTPUT_VARIABLE OPENFOAM_VERSION ERROR_QUIET RESULT_VARIABLE _of_rc OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(NOT _of_rc EQUAL 0)
    set(OPENFOAM_VERSION "")
  endif()
endif()

set(_of_stamp "${OPENFOAM_SOURCE_DIR}/../headers.stamp")
if(NOT OPENFOAM_LIBRARY OR NOT OPENFOAM_BLOCKMESH)
  set(_of_failure "The Debian OpenFOAM v1912 binaries were not found (/usr/lib/libOpenFOAM.so, /usr/bin/blockMesh). ${_of_hint}")
elseif(NOT OPENFOAM_PSTREAM_LIBRARY)
  set(_of_failure "OpenFOAM's Open MPI Pstream (/usr/lib/openmpi-system/libPstream.so) was not found: install the Debian packages openfoam and openmpi-bin. ${_of_hint}")
elseif(NOT EXISTS "${OPENFOAM_SOURCE_DIR}/OpenFOAM/lnInclude/fvCFD.H" AND NOT EXISTS "${OPENFOAM_SOURCE_DIR}/finiteVolume/lnInclude/fvCFD.H")
  set(_of_failure "OpenFOAM headers not found in OPENFOAM_SOURCE_DIR=${OPENFOAM_SOURCE_DIR} (no finiteVolume/lnInclude/fvCFD.H). ${_of_hint}")
elseif(NOT EXISTS "${_of_stamp}")
  set(_of_failure "The OpenFOAM headers in ${OPENFOAM_SOURCE_DIR} carry no version stamp (${_of_stamp}), so their version cannot be checked against the installed binaries. ${_of_hint}")
else()
  file(READ "${_of_stamp}" _of_src_version)
  string(STRIP "${_of_src_version}" _of_src_version)
  if(NOT _of_src_version STREQUAL OPENFOAM_VERSION)
    set(_of_failure "OpenFOAM source and binary versions differ: the headers in ${OPENFOAM_SOURCE_DIR} are from source version '${_of_src_version}', the installed package openfoam was built from '${OPENFOAM_VERSION}'. Building against headers of another version breaks the ABI. Delete ${OPENFOAM_SOURCE_DIR}/.. and run ./lecosim setup again.")
  endif()
endif()

include(FindPackageHandleStandardArgs)
if(_of_failure)
  set(OpenFOAM_FOUND FALSE)
  if(OpenFOAM_FIND_REQUIRED)
    message(FATAL_ERROR "${_of_failure}")
  endif()
  message(STATUS "OpenFOAM not usable: ${_of_failure}")
  return()
endif()
find_package_handle_standard_args(OpenFOAM
  REQUIRED_VARS OPENFOAM_LIBRARY OPENFOAM_FINITEVOLUME_LIBRARY OPENFOAM_MESHTOOLS_LIBRARY OPENFOAM_PSTREAM_LIBRARY
  VERSION_VAR OPENFOAM_VERSION)

function(_of_imported name lib)
  if(NOT TARGET OpenFOAM::${name})
    add_library(OpenFOAM::${name} SHARED IMPORTED)
    set_target_properties(OpenFOAM::${name} PROPERTIES IMPORTED_LOCATION ${lib})
    set(_incs)
    foreach(d ${ARGN})
      list(APPEND _incs ${OPENFOAM_SOURCE_DIR}/${d}/lnInclude)
    endforeach()
    # SYSTEM: OpenFOAM's own warnings are not ours to fix.
    set_target_properties(OpenFOAM::${name} PROPERTIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES "${_incs}"
                                                     INTERFACE_INCLUDE_DIRECTORIES "${_incs}")
  endif()
endfunction()

# Flags as wmake's linux64Gcc DPInt32 rules set them for the Debian build.
_of_imported(OpenFOAM ${OPENFOAM_LIBRARY} OpenFOAM OSspecific/POSIX)
set_property(TARGET OpenFOAM::OpenFOAM PROPERTY INTERFACE_COMPILE_DEFINITIONS
  OPENFOAM=1912 WM_DP WM_LABEL_SIZE=32 NoRepository)
set_property(TARGET OpenFOAM::OpenFOAM PROPERTY INTERFACE_COMPILE_OPTIONS -m64 -pthread -ftemplate-depth-100)
set_property(TARGET OpenFOAM::OpenFOAM PROPERTY INTERFACE_LINK_LIBRARIES ${OPENFOAM_PSTREAM_LIBRARY} dl m)
_of_imported(meshTools ${OPENFOAM_MESHTOOLS_LIBRARY} meshTools)
set_property(TARGET OpenFOAM::meshTools PROPERTY INTERFACE_LINK_LIBRARIES OpenFOAM::OpenFOAM)
_of_imported(finiteVolume ${OPENFOAM_FINITEVOLUME_LIBRARY} finiteVolume)
set_property(TARGET OpenFOAM::finiteVolume PROPERTY INTERFACE_LINK_LIBRARIES OpenFOAM::meshTools OpenFOAM::OpenFOAM)

# openfoam_add_application(<name> SOURCES ... [LIBS ...]): an OpenFOAM solver linked as wmake links one.
function(openfoam_add_application name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  # The solver's own .H files (createFields.H, UEqn.H, ...) come first, as wmake's -I. does.
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE OpenFOAM::finiteVolume ${ARG_LIBS})
  # wmake links with --no-as-needed so that libraries which register models at load time stay loaded;
  # the RPATH (not RUNPATH) makes the Open MPI libPstream win over the dummy one in /usr/lib.
  target_link_options(${name} PRIVATE -Wl,--no-as-needed -Wl,--disable-new-dtags)
  set_target_properties(${name} PROPERTIES
    BUILD_RPATH "/usr/lib/openmpi-system;/usr/lib"
    INSTALL_RPATH "/usr/lib/openmpi-system;/usr/lib"
    RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
endfunction()
mark_as_advanced(OPENFOAM_LIBRARY OPENFOAM_FINITEVOLUME_LIBRARY OPENFOAM_MESHTOOLS_LIBRARY OPENFOAM_PSTREAM_LIBRARY OPENFOAM_BLOCKMESH)
