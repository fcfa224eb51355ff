# starbench-simd: the simulated turntable, star simulator and environment monitor served
# over Modbus TCP and the star sensor over the star-sensor protocol (hal/remote), for the
# backends' tests and for trying the workstation against "real" devices. Headless: Qt Core only (profiles and register maps as resources).
add_executable(starbench-simd
  main.cpp simd.cpp simd.h simd_options.cpp simd_options.h control_channel.cpp control_channel.h
  sim_units.h turntable_unit.cpp instrument_units.cpp telemetry_emitter.cpp telemetry_emitter.h)
target_link_libraries(starbench-simd PRIVATE hal_modbus hal_remote hal_sim hal_telemetry Qt6::Core)
target_include_directories(starbench-simd PRIVATE "${STARBENCH_INCLUDE_ROOTS}/app")
starbench_compile_options(starbench-simd)
file(GLOB simd_profiles CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/resources/profiles/*.json")
qt_add_resources(starbench-simd "simd_profiles"
  PREFIX "/"
  BASE "${PROJECT_SOURCE_DIR}/resources"
  FILES ${simd_profiles})
set_target_properties(starbench-simd PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin"
  INSTALL_RPATH "$ORIGIN/../lib/starbench")
install(TARGETS starbench-simd RUNTIME DESTINATION bin)
