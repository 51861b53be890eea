# Benchmark of the collision engine (figures for docs/collision.md); not part of the test suite.
add_executable(bench_collision bench_collision.cpp)
target_link_libraries(bench_collision PRIVATE lecosim_collision benchmark::benchmark)
# the 3D column's packed bed at rest (BM_RestingBed3D)
target_compile_definitions(bench_collision PRIVATE
  LECOSIM_BED3D_FILE="${PROJECT_SOURCE_DIR}/cases/wachem2001/beds/settled-3D-N17562-seed2001.data")

# The resting dense bed (enduring contacts): before/after of the resting-contact rule.
add_executable(bench_resting_bed bench_resting_bed.cpp)
target_link_libraries(bench_resting_bed PRIVATE lecosim_collision)

# Replay hash: fixed beds through the engine, one hash over every step's x, v, omega and counts;
# a refactoring must print the same hashes (not run by ./lecosim bench: no bench_ prefix).
add_executable(replay_hash replay_hash.cpp)
target_link_libraries(replay_hash PRIVATE lecosim_collision)
