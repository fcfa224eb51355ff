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
# The GenICam stream's benchmark (a plain program: it starts Aravis's fake camera process).
#   build/<preset>/bin/genicam_bench [--seconds 60] [--rate HZ] [--size 2048]
add_executable(genicam_bench genicam/genicam_bench.cpp ${PROJECT_SOURCE_DIR}/tests/hal/genicam_fake.cpp)
target_link_libraries(genicam_bench PRIVATE hal_genicam hal_sim core_spots PkgConfig::ARAVIS)
target_include_directories(genicam_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/hal)
target_compile_definitions(genicam_bench PRIVATE STARBENCH_ARV_FAKE_CAMERA="${ARV_FAKE_GV_CAMERA}")
starbench_compile_options(genicam_bench)
set_target_properties(genicam_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
