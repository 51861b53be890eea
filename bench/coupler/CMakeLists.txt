# One full exchange (particles -> grid, grid -> particles, forces) for 1e3 .. 1e6 particles.
add_executable(bench_coupler_exchange bench_exchange.cpp)
target_link_libraries(bench_coupler_exchange PRIVATE lecosim::coupler benchmark::benchmark)
