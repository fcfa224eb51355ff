# Reading and writing the files a user names: a bounded reader for configuration files,
# an all-or-nothing writer for outputs, and the duplicate-key scan of JSON text. Plain
# C++ (POSIX), no Qt: the lowest target, so hal backends, core, ui and app all use it.
starbench_library(hal_files hal/files ${CMAKE_CURRENT_SOURCE_DIR}
  SOURCES
    atomic_write.cpp bounded_read.cpp json_duplicate_keys.cpp)
