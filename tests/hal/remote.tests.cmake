# The star sensor over TCP (hal/remote, docs/SENSOR_PROTOCOL.md). Included from
# tests/CMakeLists.txt: paths are relative to tests/.
# The protocol without simd: codec, the server on garbage, the client on bad servers.
starbench_gtest(hal_remote_protocol_tests unit
  SOURCES hal/remote_protocol_test.cpp hal/remote_server_test.cpp hal/remote_server_limits_test.cpp
          hal/remote_client_test.cpp
  LIBS hal_remote hal_sim)
# Against starbench-simd processes the tests start on free ports, with the Modbus
# instruments of the same world.
starbench_gtest(hal_remote_tests modbus
  SOURCES hal/remote_conformance_test.cpp hal/remote_coupling_test.cpp hal/remote_fault_test.cpp
          hal/remote_simd.cpp hal/modbus_simd_process.cpp
  LIBS hal_remote hal_modbus hal_sim hal_conformance)
target_compile_definitions(hal_remote_tests PRIVATE STARBENCH_SIMD_EXECUTABLE="$<TARGET_FILE:starbench-simd>"
  STARBENCH_PROFILES_DIR="${PROJECT_SOURCE_DIR}/resources/profiles")
add_dependencies(hal_remote_tests starbench-simd)
if(STARBENCH_BUILD_BENCHMARKS)  # Google Benchmark of the sensor link, not run by ctest: bin/hal_remote_bench
  find_package(benchmark REQUIRED)
  add_executable(hal_remote_bench hal/remote_bench.cpp hal/remote_simd.cpp hal/modbus_simd_process.cpp)
  target_link_libraries(hal_remote_bench PRIVATE hal_remote hal_modbus GTest::gtest benchmark::benchmark)
  target_include_directories(hal_remote_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(hal_remote_bench PRIVATE STARBENCH_SIMD_EXECUTABLE="$<TARGET_FILE:starbench-simd>")
  add_dependencies(hal_remote_bench starbench-simd)
  starbench_compile_options(hal_remote_bench)
  set_target_properties(hal_remote_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
endif()
