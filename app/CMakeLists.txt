# The application: the command line, the composition root, and the program.
# app_lib holds everything but main(), so tests build the real application.
starbench_library(app_lib app ${CMAKE_CURRENT_SOURCE_DIR}
  SOURCES
    application.cpp application.h
    cli/options.cpp cli/options.h
    cli/profile_command.cpp cli/profile_command.h
    cli/spots_command.cpp cli/spots_command.h
    cli/subcommands.cpp cli/subcommands.h
    composition_root.cpp composition_root.h
    headless_run.cpp headless_run.h
    headless_static.cpp headless_static.h
    profiles.cpp profiles.h
    result_file.cpp result_file.h)
target_link_libraries(app_lib PUBLIC ui core hal_sim)
qt_add_resources(app_lib "starbench"
  PREFIX "/"
  BASE "${PROJECT_SOURCE_DIR}/resources"
  FILES
    "${PROJECT_SOURCE_DIR}/resources/icons/starbench.svg"
    "${PROJECT_SOURCE_DIR}/resources/profiles/default.json"
    "${PROJECT_SOURCE_DIR}/resources/profiles/ideal.json")
set_target_properties(app_lib PROPERTIES AUTOMOC ON)
target_compile_definitions(app_lib PRIVATE STARBENCH_VERSION="${PROJECT_VERSION}")

add_executable(starbench main.cpp)
target_link_libraries(starbench PRIVATE app_lib)
starbench_compile_options(starbench)
set_target_properties(starbench PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin"
  INSTALL_RPATH "$ORIGIN/../lib/starbench")
install(TARGETS starbench RUNTIME DESTINATION bin)
