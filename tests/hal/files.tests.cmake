# The file helpers every layer reads and writes user files with (hal/files). Included from
# tests/CMakeLists.txt: paths are relative to tests/.
starbench_gtest(hal_files_tests unit
  SOURCES hal/files_bounded_read_test.cpp hal/files_atomic_write_test.cpp hal/files_json_duplicate_keys_test.cpp
  LIBS hal_files)
