# The file helpers below everything (bounded reads, all-or-nothing writes, duplicate JSON keys).
add_subdirectory(files)
# The device interfaces: pure C++ headers, no backend, no Qt. Whatever links them has the
# file helpers too.
add_library(hal INTERFACE)
starbench_publish_headers(hal hal/api ${CMAKE_CURRENT_SOURCE_DIR}/api INTERFACE)
target_link_libraries(hal INTERFACE hal_files)
# The backends, one folder and one target each, sources listed in the folder's
# CMakeLists.txt. A backend may use core's maths libraries (core_geometry, core_spots,
# core_imageio), named before core/ defines them, which CMake allows.
add_subdirectory(camera)
add_subdirectory(modbus)
add_subdirectory(remote)
add_subdirectory(replay)
add_subdirectory(sim)
add_subdirectory(telemetry)
