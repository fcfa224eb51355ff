# The run's safety on a starbench-simd bench: an emergency stop from an independent Modbus
# client (pymodbus), the hold, and a person's clear. Included from tests/CMakeLists.txt.
starbench_qtest(app_safety_e2e_test modbus TIMEOUT 300 SOURCES app/safety_e2e_test.cpp LIBS Qt6::Core)
target_compile_definitions(app_safety_e2e_test PRIVATE STARBENCH_EXECUTABLE="$<TARGET_FILE:starbench>"
  STARBENCH_SIMD_EXECUTABLE="$<TARGET_FILE:starbench-simd>" STARBENCH_TESTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
add_dependencies(app_safety_e2e_test starbench starbench-simd)
