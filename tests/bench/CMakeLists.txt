# Google Benchmark programs: built by default, not run by ctest.
#   build/<preset>/bin/starbench_bench [--benchmark_filter=REGEX]
# Every .cpp in this folder is part of it.
find_package(benchmark REQUIRED)
file(GLOB bench_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_executable(starbench_bench ${bench_sources})
target_link_libraries(starbench_bench PRIVATE core hal_sim benchmark::benchmark_main SQLite::SQLite3)
starbench_compile_options(starbench_bench)
set_target_properties(starbench_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
