# The run's safety on a starbench-simd bench: an emergency stop from an independent Modbus
# client (pymodbus), the hold, and a person's clear. Included from tests/CMakeLists.txt.
starbench_qtest(app_safety_e2e_test modbus TIMEOUT 300 SOURCES app/safety_e2e_test.cpp LIBS Qt6::Core)
target_compile_definitions(app_safety_e2e_test PRIVATE STARBENCH_EXECUTABLE="$<TARGET_FILE:starbench>"
  STARBENCH_SIMD_EXECUTABLE="$<TARGET_FILE:starbench-simd>" STARBENCH_TESTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
add_dependencies(app_safety_e2e_test starbench starbench-simd)
# The bench lost mid-run (simd frozen by SIGSTOP, or killed): the hold (exit 5, the session
# open), and the resume once it is back.
starbench_qtest(app_bench_loss_e2e_test modbus TIMEOUT 600 SOURCES app/bench_loss_e2e_test.cpp
  LIBS Qt6::Core SQLite::SQLite3)
target_compile_definitions(app_bench_loss_e2e_test PRIVATE STARBENCH_EXECUTABLE="$<TARGET_FILE:starbench>"
  STARBENCH_SIMD_EXECUTABLE="$<TARGET_FILE:starbench-simd>")
add_dependencies(app_bench_loss_e2e_test starbench starbench-simd)
