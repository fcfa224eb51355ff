# Google Benchmark programs: built by default, not run by ctest.
#   build/<preset>/bin/starbench_bench [--benchmark_filter=REGEX]
# Every .cpp in this folder is part of it.
find_package(benchmark REQUIRED)
file(GLOB bench_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_executable(starbench_bench ${bench_sources})
target_link_libraries(starbench_bench PRIVATE core hal_sim hal_telemetry hal_modbus benchmark::benchmark_main SQLite::SQLite3)
starbench_compile_options(starbench_bench)
set_target_properties(starbench_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
# The archive's benchmark (a plain program: it starts a PostgreSQL of its own).
#   build/<preset>/bin/archive_bench SESSION.starbench
add_executable(archive_bench archive/archive_bench.cpp)
target_link_libraries(archive_bench PRIVATE core_archive)
target_include_directories(archive_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
starbench_compile_options(archive_bench)
set_target_properties(archive_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
