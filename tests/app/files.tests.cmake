# The files a user gives starbench and the files it writes, through the real executable.
# Included from tests/CMakeLists.txt: paths are relative to tests/.
starbench_qtest(app_input_files_e2e_test e2e SOURCES app/input_files_e2e_test.cpp LIBS Qt6::Core)
target_compile_definitions(app_input_files_e2e_test PRIVATE STARBENCH_EXECUTABLE="$<TARGET_FILE:starbench>")
add_dependencies(app_input_files_e2e_test starbench)
starbench_qtest(app_output_files_e2e_test e2e TIMEOUT 300 SOURCES app/output_files_e2e_test.cpp
  LIBS Qt6::Core SQLite::SQLite3)
target_compile_definitions(app_output_files_e2e_test PRIVATE STARBENCH_EXECUTABLE="$<TARGET_FILE:starbench>")
add_dependencies(app_output_files_e2e_test starbench)
target_compile_definitions(app_input_files_e2e_test PRIVATE STARBENCH_PROFILES_DIR="${PROJECT_SOURCE_DIR}/resources/profiles")
