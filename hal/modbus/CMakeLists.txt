# Backends over Modbus TCP/RTU (libmodbus), their register maps, and the Modbus TCP and
# RTU server the simulated instruments use. The only target that links libmodbus.
find_package(Threads REQUIRED)
starbench_library(hal_modbus hal/modbus ${CMAKE_CURRENT_SOURCE_DIR}
  SOURCES
    device_io.cpp link_config.cpp modbus_backends.cpp modbus_environment_monitor.cpp
    modbus_link.cpp modbus_server.cpp modbus_star_simulator.cpp modbus_transport.cpp
    modbus_turntable.cpp pseudo_terminal.cpp register_codec.cpp register_map.cpp
    register_map_parse.cpp register_map_roles.cpp register_values.cpp request_decode.cpp
    request_framing.cpp)
target_link_libraries(hal_modbus PUBLIC hal core_json Qt6::Core PRIVATE PkgConfig::LIBMODBUS Threads::Threads)

# The shipped register maps, compiled in as :/registermaps/NAME.json.
file(GLOB register_maps CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/resources/registermaps/*.json")
qt_add_resources(hal_modbus "registermaps"
  PREFIX "/registermaps"
  BASE "${PROJECT_SOURCE_DIR}/resources/registermaps"
  FILES ${register_maps})
install(FILES ${register_maps} DESTINATION share/starbench/registermaps)  # templates for real instruments
