# Backends over Modbus TCP/RTU (libmodbus). The only target that links libmodbus.
starbench_library(hal_modbus hal/modbus ${CMAKE_CURRENT_SOURCE_DIR} SOURCES register_codec.cpp)
target_link_libraries(hal_modbus PUBLIC hal PRIVATE PkgConfig::LIBMODBUS)
