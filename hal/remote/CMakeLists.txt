# The star sensor over TCP (docs/SENSOR_PROTOCOL.md): the protocol's codec, the client
# backend (RemoteStarSensor) and the server that starbench-simd runs. POSIX sockets, no Qt.
find_package(Threads REQUIRED)
starbench_library(hal_remote hal/remote ${CMAKE_CURRENT_SOURCE_DIR}
  SOURCES
    remote_star_sensor.cpp sensor_dispatch.cpp sensor_payloads.cpp sensor_protocol.cpp
    sensor_server.cpp socket_io.cpp)
target_link_libraries(hal_remote PUBLIC hal PRIVATE Threads::Threads)
