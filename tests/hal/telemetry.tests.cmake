# A star sensor's own telemetry (hal/telemetry, docs/TELEMETRY.md). Included from
# tests/CMakeLists.txt: paths are relative to tests/.
# The checks, descriptions and decoder on bytes in memory.
starbench_gtest(hal_telemetry_unit_tests unit
  SOURCES hal/telemetry_checks_test.cpp hal/telemetry_description_test.cpp hal/telemetry_decoder_test.cpp
          hal/telemetry_docs_test.cpp
  LIBS hal_telemetry hal_modbus core_json)
target_compile_definitions(hal_telemetry_unit_tests PRIVATE
  STARBENCH_TELEMETRY_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data/telemetry"
  STARBENCH_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs")
# The sensor on a pseudo-terminal, UDP and TCP, its commands and its faults.
starbench_gtest(hal_telemetry_link_tests modbus
  SOURCES hal/telemetry_sensor_test.cpp
  LIBS hal_telemetry hal_modbus)
target_compile_definitions(hal_telemetry_link_tests PRIVATE
  STARBENCH_TELEMETRY_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data/telemetry")
# The peer check: a Python sensor (pyserial, no StarBench code) over a null-modem pty pair.
starbench_gtest(hal_telemetry_peer_tests modbus
  SOURCES hal/telemetry_peer_test.cpp
  LIBS hal_telemetry hal_modbus)
target_compile_definitions(hal_telemetry_peer_tests PRIVATE
  STARBENCH_TELEMETRY_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data/telemetry"
  STARBENCH_TELEMETRY_EMITTER="${CMAKE_CURRENT_SOURCE_DIR}/hal/telemetry_peer_emitter.py")
# A bench file with the star sensor on "telemetry", read and opened.
starbench_gtest(app_telemetry_bench_tests sim
  SOURCES app/telemetry_bench_test.cpp
  LIBS app_lib)
# te-static end to end on a simd whose sensor speaks telemetry (UDP and pty), against the
# plain simd bench; and a star procedure refused on a description without star centroids.
starbench_qtest(app_telemetry_e2e_test e2e TIMEOUT 300 SOURCES app/telemetry_e2e_test.cpp LIBS Qt6::Core)
target_include_directories(app_telemetry_e2e_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/app)
target_compile_definitions(app_telemetry_e2e_test PRIVATE STARBENCH_EXECUTABLE="$<TARGET_FILE:starbench>"
  STARBENCH_SIMD_EXECUTABLE="$<TARGET_FILE:starbench-simd>"
  STARBENCH_TELEMETRY_DESCRIPTIONS_DIR="${PROJECT_SOURCE_DIR}/resources/telemetry")
add_dependencies(app_telemetry_e2e_test starbench starbench-simd)
# Alone: the plain simd bench renders and centroids a 13-star frame for each 5 Hz attitude,
# and beside another test's simd on two cores its samples come late and unevenly.
set_tests_properties(app_telemetry_e2e_test PROPERTIES RUN_SERIAL TRUE)
# The whole acceptance campaign on simd's telemetry (UDP and pty), the star steps on the
# centroids the sensor reports, against the plain simd bench.
starbench_qtest(app_telemetry_campaign_e2e_test e2e TIMEOUT 1200 SOURCES app/telemetry_campaign_e2e_test.cpp
  LIBS Qt6::Core)
target_include_directories(app_telemetry_campaign_e2e_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/app ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(app_telemetry_campaign_e2e_test PRIVATE STARBENCH_EXECUTABLE="$<TARGET_FILE:starbench>"
  STARBENCH_SIMD_EXECUTABLE="$<TARGET_FILE:starbench-simd>")
add_dependencies(app_telemetry_campaign_e2e_test starbench starbench-simd)
# Three campaigns in one test function on a real-time bench (about 480 s on two cores,
# longer under the sanitizers): beyond QtTest's 300 s per function.
set_tests_properties(app_telemetry_campaign_e2e_test PROPERTIES
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen;QTEST_FUNCTION_TIMEOUT=1140000")
# The attitude-stream conformance suite on simd's telemetry over a pty and UDP.
starbench_gtest(hal_telemetry_conformance_tests modbus
  SOURCES hal/telemetry_conformance_test.cpp hal/modbus_simd_process.cpp
  LIBS hal_telemetry hal_modbus hal_conformance)
target_compile_definitions(hal_telemetry_conformance_tests PRIVATE
  STARBENCH_SIMD_EXECUTABLE="$<TARGET_FILE:starbench-simd>" STARBENCH_PROFILES_DIR="${PROJECT_SOURCE_DIR}/resources/profiles")
add_dependencies(hal_telemetry_conformance_tests starbench-simd)
# A telemetry link lost mid-run (simd killed: UDP silent, pty hung up): a held run, the
# committed steps kept.
starbench_qtest(app_telemetry_loss_e2e_test e2e TIMEOUT 300 SOURCES app/telemetry_loss_e2e_test.cpp
  LIBS Qt6::Core SQLite::SQLite3)
target_include_directories(app_telemetry_loss_e2e_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/app ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(app_telemetry_loss_e2e_test PRIVATE STARBENCH_EXECUTABLE="$<TARGET_FILE:starbench>"
  STARBENCH_SIMD_EXECUTABLE="$<TARGET_FILE:starbench-simd>")
add_dependencies(app_telemetry_loss_e2e_test starbench starbench-simd)
