# coupler: the exchange layer. Depends on the C++ standard library and Eigen only.
file(GLOB_RECURSE _coupler_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(lecosim_coupler ${_coupler_sources})
add_library(lecosim::coupler ALIAS lecosim_coupler)
target_include_directories(lecosim_coupler PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(lecosim_coupler PUBLIC Eigen3::Eigen)
target_compile_options(lecosim_coupler PRIVATE -Wall -Wextra)
