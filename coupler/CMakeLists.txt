# coupler: the exchange layer. Depends on the C++ standard library and Eigen only.
file(GLOB_RECURSE _coupler_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(lecosim_coupler ${_coupler_sources})
add_library(lecosim::coupler ALIAS lecosim_coupler)
target_include_directories(lecosim_coupler PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(lecosim_coupler PUBLIC Eigen3::Eigen)
target_compile_options(lecosim_coupler PRIVATE -Wall -Wextra)
# The batch loops (drag laws, weights, exchange kernels, smoothing) vectorise only if the compiler
# may evaluate both sides of a select; no FP trap can come from them (their inputs are checked
# before: finite positions inside the grid, positive diameters, finite gas fields; fast_math.hpp).
# No contraction into FMA keeps the batches bit for bit equal to the scalar formulas and the
# results the same on every x86-64 (the AVX2 clones and the SSE2 default give the same numbers).
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set_source_files_properties(
    src/drag.cpp src/averaging.cpp src/exchange_kernels.cpp src/smoothing.cpp PROPERTIES
    COMPILE_OPTIONS "-fno-trapping-math;-ffp-contract=off;-fopenmp-simd;-Wno-psabi")
endif()
