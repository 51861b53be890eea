add_executable(lecosim-bed-count bed_count.cpp)
target_link_libraries(lecosim-bed-count PRIVATE lecosim::coupler)
set_target_properties(lecosim-bed-count PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
