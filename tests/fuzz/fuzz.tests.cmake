# Every fuzz target's corpus, replayed as a test of the normal build (tests/fuzz/fuzz_targets.cmake).
include(${CMAKE_CURRENT_LIST_DIR}/fuzz_targets.cmake)
