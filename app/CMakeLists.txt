# The application: the command line, the composition root, and the program.
# app_lib holds everything but main(), so tests build the real application.
# Sources: every .cpp/.h of app/ and app/cli/ except main.cpp; app/simd/ is its own program.
file(GLOB app_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp" "${CMAKE_CURRENT_SOURCE_DIR}/*.h"
  "${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp" "${CMAKE_CURRENT_SOURCE_DIR}/cli/*.h")
list(REMOVE_ITEM app_sources "${CMAKE_CURRENT_SOURCE_DIR}/main.cpp")
starbench_library(app_lib app ${CMAKE_CURRENT_SOURCE_DIR} SOURCES ${app_sources})
target_link_libraries(app_lib PUBLIC ui core core_archive hal_sim hal_modbus hal_replay hal_remote hal_camera hal_genicam hal_telemetry)
# Shipped data: simulator profiles, bench configurations, register maps, unit specifications, the icon.
file(GLOB shipped_resources CONFIGURE_DEPENDS
  "${PROJECT_SOURCE_DIR}/resources/profiles/*.json"
  "${PROJECT_SOURCE_DIR}/resources/benches/*.json"
  "${PROJECT_SOURCE_DIR}/resources/registermaps/*.json"
  "${PROJECT_SOURCE_DIR}/resources/specs/*.json")
qt_add_resources(app_lib "starbench"
  PREFIX "/"
  BASE "${PROJECT_SOURCE_DIR}/resources"
  FILES "${PROJECT_SOURCE_DIR}/resources/icons/starbench.svg" ${shipped_resources})
set_target_properties(app_lib PROPERTIES AUTOMOC ON)
target_compile_definitions(app_lib PRIVATE STARBENCH_VERSION="${PROJECT_VERSION}")

add_executable(starbench main.cpp)
target_link_libraries(starbench PRIVATE app_lib)
starbench_compile_options(starbench)
set_target_properties(starbench PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin"
  INSTALL_RPATH "$ORIGIN/../lib/starbench")
install(TARGETS starbench RUNTIME DESTINATION bin)
add_subdirectory(simd)
