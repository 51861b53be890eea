# lecosim: Lagrangian-Eulerian co-simulation of gas-solid fluidized beds.
# One build for all components; the dependency arrows point one way:
#   coupler  <-  liggghts_fix, foam_solver  <-  cases, tests, bench
cmake_minimum_required(VERSION 3.18)
project(lecosim VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)

# Components that need a host code can be switched off, e.g. to work on the coupler alone.
option(LECOSIM_WITH_LIGGGHTS "Build the LIGGGHTS styles and the drop-in LIGGGHTS executable" ON)
option(LECOSIM_WITH_OPENFOAM "Build the OpenFOAM solver (needs LECOSIM_WITH_LIGGGHTS)" ON)
option(LECOSIM_WITH_BENCHMARKS "Build the Google Benchmark programs in bench/" ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)

if(LECOSIM_WITH_LIGGGHTS OR LECOSIM_WITH_OPENFOAM)
  find_package(MPI COMPONENTS CXX QUIET)
  if(NOT MPI_CXX_FOUND)
    message(FATAL_ERROR
      "MPI (C++) was not found. LIGGGHTS and OpenFOAM from Debian run on Open MPI: install the "
      "Debian packages openmpi-bin and libopenmpi-dev (./lecosim setup does it), or configure with "
      "-DLECOSIM_WITH_LIGGGHTS=OFF -DLECOSIM_WITH_OPENFOAM=OFF to build the coupler alone.")
  endif()
endif()
if(LECOSIM_WITH_LIGGGHTS)
  find_package(LIGGGHTS REQUIRED)
endif()
if(LECOSIM_WITH_OPENFOAM)
  if(NOT LECOSIM_WITH_LIGGGHTS)
    message(FATAL_ERROR "LECOSIM_WITH_OPENFOAM=ON needs LECOSIM_WITH_LIGGGHTS=ON: the solver runs LIGGGHTS in its process.")
  endif()
  find_package(OpenFOAM REQUIRED)
endif()

enable_testing()

add_subdirectory(coupler)
add_subdirectory(liggghts_fix)
if(LECOSIM_WITH_OPENFOAM)
  add_subdirectory(foam_solver)
endif()
add_subdirectory(cases)
add_subdirectory(tests)
if(LECOSIM_WITH_BENCHMARKS)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  else()
    message(STATUS "Google Benchmark not found: bench/ is skipped (Debian package libbenchmark-dev)")
  endif()
endif()
