# The device interfaces: pure C++ headers, no backend, no Qt.
add_library(hal INTERFACE)
starbench_publish_headers(hal hal/api ${CMAKE_CURRENT_SOURCE_DIR}/api INTERFACE)
add_subdirectory(replay)
add_subdirectory(remote)
add_subdirectory(camera)
