# A star sensor heard through its own telemetry (docs/TELEMETRY.md): frame descriptions as
# data, their checks, the streaming decoder, the command and frame encoder, the serial,
# UDP and TCP links, and the StarSensor backend. Qt only for JSON and the shipped files;
# descriptions are read with core/json's strict reader.
find_package(Threads REQUIRED)
starbench_library(hal_telemetry hal/telemetry ${CMAKE_CURRENT_SOURCE_DIR}
  SOURCES
    checks.cpp description_fields.cpp description_parse.cpp frame_decoder.cpp frame_encoder.cpp tag_clock.cpp
    telemetry_star_sensor.cpp transport.cpp)
target_link_libraries(hal_telemetry PUBLIC hal Qt6::Core PRIVATE core_json Threads::Threads)

# The shipped descriptions, compiled in as :/telemetry/NAME.json.
file(GLOB telemetry_descriptions CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/resources/telemetry/*.json")
qt_add_resources(hal_telemetry "telemetry"
  PREFIX "/telemetry"
  BASE "${PROJECT_SOURCE_DIR}/resources/telemetry"
  FILES ${telemetry_descriptions})
install(FILES ${telemetry_descriptions} DESTINATION share/starbench/telemetry)  # templates for real sensors
