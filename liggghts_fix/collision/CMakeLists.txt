# lecosim_collision: event-driven hard-sphere collisions with Louge's three-parameter operator.
# Plain C++17 + Eigen and lecosim::coupler (its error framework and clock); no LIGGGHTS or OpenFOAM
# header, so it is unit-tested alone (tests/unit/collision).
add_library(lecosim_collision STATIC
  src/louge.cpp
  src/config.cpp
  src/engine.cpp
  src/boundary_consistency.cpp)
add_library(lecosim::collision ALIAS lecosim_collision)
target_include_directories(lecosim_collision PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(lecosim_collision PUBLIC Eigen3::Eigen lecosim::coupler)
target_compile_options(lecosim_collision PRIVATE -Wall -Wextra)
set_target_properties(lecosim_collision PROPERTIES POSITION_INDEPENDENT_CODE ON)
