# Google Benchmark programs: built by default, not run by ctest.
#   build/<preset>/bin/starbench_bench
find_package(benchmark REQUIRED)
add_executable(starbench_bench core_bench.cpp sim_bench.cpp)
target_link_libraries(starbench_bench PRIVATE core hal_sim benchmark::benchmark_main)
starbench_compile_options(starbench_bench)
set_target_properties(starbench_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
