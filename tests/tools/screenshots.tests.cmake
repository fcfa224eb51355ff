# Not a test: the tool that grabs docs/images from the running workstation (docs/GUI.md).
add_executable(starbench_screenshots tools/screenshots.cpp)
target_link_libraries(starbench_screenshots PRIVATE app_lib)
starbench_compile_options(starbench_screenshots)
set_target_properties(starbench_screenshots PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
