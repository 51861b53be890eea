if(TARGET lecosim-liggghts)
  # An unmodified upstream tutorial from Debian's liggghts-doc package.
  set(_tutorials /usr/share/doc/liggghts/examples/LIGGGHTS/Tutorials_public)
  if(NOT EXISTS ${_tutorials}/packing/in.packing)
    message(FATAL_ERROR "LIGGGHTS tutorials not found in ${_tutorials}: install the Debian package liggghts-doc (./lecosim setup does it)")
  endif()
  add_test(NAME liggghts_dropin_packing
    COMMAND ${LECOSIM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_dropin.py
            ${LIGGGHTS_EXECUTABLE} $<TARGET_FILE:lecosim-liggghts> ${_tutorials}/packing in.packing
            ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(liggghts_dropin_packing PROPERTIES LABELS "integration;liggghts_fix" TIMEOUT 600)
endif()
