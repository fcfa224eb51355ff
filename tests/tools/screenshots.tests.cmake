# Not a test: the tool that grabs docs/images from the running workstation (docs/GUI.md).
add_executable(starbench_screenshots tools/screenshots.cpp)
target_link_libraries(starbench_screenshots PRIVATE app_lib)
starbench_compile_options(starbench_screenshots)
set_target_properties(starbench_screenshots PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
# Not a test either: the main window's live view on the genicam bench with an in-process
# star-rendering fake camera (docs/CAMERA.md).
add_executable(starbench_genicam_screenshot tools/genicam_screenshot.cpp hal/genicam_fake.cpp)
target_link_libraries(starbench_genicam_screenshot PRIVATE app_lib hal_genicam hal_sim PkgConfig::ARAVIS)
target_include_directories(starbench_genicam_screenshot PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/hal)
target_compile_definitions(starbench_genicam_screenshot PRIVATE STARBENCH_ARV_FAKE_CAMERA="${ARV_FAKE_GV_CAMERA}"
  STARBENCH_BENCHES_DIR="${PROJECT_SOURCE_DIR}/resources/benches")
starbench_compile_options(starbench_genicam_screenshot)
set_target_properties(starbench_genicam_screenshot PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
