# FindLIGGGHTS: Debian's LIGGGHTS-PUBLIC 3.8 (packages liggghts, libliggghts-dev).
# Defines the imported target LIGGGHTS::LIGGGHTS and LIGGGHTS_EXECUTABLE (the stock /usr/bin/liggghts).
find_path(LIGGGHTS_INCLUDE_DIR NAMES lammps.h modify.h PATH_SUFFIXES liggghts)
find_library(LIGGGHTS_LIBRARY NAMES liggghts)
find_program(LIGGGHTS_EXECUTABLE NAMES liggghts)

# The headers carry no LIGGGHTS version (version.h holds the LAMMPS date); ask dpkg.
find_program(_lig_dpkg dpkg-query)
if(_lig_dpkg)
  execute_process(COMMAND ${_lig_dpkg} -W "-f=\${Version}" libliggghts-dev
    OUTPUT_VARIABLE _lv ERROR_QUIET RESULT_VARIABLE _lrc)
  if(_lrc EQUAL 0)
    string(REGEX MATCH "^[0-9]+\\.[0-9]+\\.[0-9]+" LIGGGHTS_VERSION "${_lv}")
  endif()
endif()

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(LIGGGHTS
  REQUIRED_VARS LIGGGHTS_LIBRARY LIGGGHTS_INCLUDE_DIR
  VERSION_VAR LIGGGHTS_VERSION
  REASON_FAILURE_MESSAGE
    "Debian's LIGGGHTS 3.8 was not found (headers lammps.h in /usr/include/liggghts, libliggghts.so). Install the Debian packages liggghts and libliggghts-dev (./lecosim setup does it), or configure with -DLECOSIM_WITH_LIGGGHTS=OFF -DLECOSIM_WITH_OPENFOAM=OFF.")

if(LIGGGHTS_FOUND AND NOT TARGET LIGGGHTS::LIGGGHTS)
  add_library(LIGGGHTS::LIGGGHTS SHARED IMPORTED)
  set_target_properties(LIGGGHTS::LIGGGHTS PROPERTIES
    IMPORTED_LOCATION ${LIGGGHTS_LIBRARY}
    # Debian builds LIGGGHTS with the default integer sizes; state them so that no consumer differs.
    INTERFACE_COMPILE_DEFINITIONS "LAMMPS_SMALLBIG"
    INTERFACE_INCLUDE_DIRECTORIES ${LIGGGHTS_INCLUDE_DIR})
  target_link_libraries(LIGGGHTS::LIGGGHTS INTERFACE MPI::MPI_CXX)
endif()
mark_as_advanced(LIGGGHTS_INCLUDE_DIR LIGGGHTS_LIBRARY LIGGGHTS_EXECUTABLE)
