# The live star-spot view and the turntable jog (offscreen QtTest; the jog tests on a
# simulated bench with the virtual clock, built by the application's composition root).
starbench_qtest(ui_live_frame_test ui SOURCES ui/live_frame_test.cpp LIBS ui)
starbench_qtest(ui_live_acquisition_test ui SOURCES ui/live_acquisition_test.cpp LIBS ui)
starbench_qtest(ui_jog_panel_test ui SOURCES ui/jog_panel_test.cpp LIBS app_lib)
starbench_qtest(ui_jog_star_placement_test ui SOURCES ui/jog_star_placement_test.cpp LIBS app_lib)

if(STARBENCH_BUILD_BENCHMARKS)
  # tests/bench/ui_live_bench.cpp is part of starbench_bench (every .cpp of tests/bench is):
  # it benchmarks processFrame, so that program links the ui layer.
  if(TARGET starbench_bench)
    target_link_libraries(starbench_bench PRIVATE ui)
  endif()
  # The live view on the simulated bench in real time: frames/s delivered and painted, and
  # the UI event loop's latency. Not run by ctest: bin/ui_live_rate [--seconds S] [--exposure-ms MS]
  add_executable(ui_live_rate bench/live/ui_live_rate.cpp)
  target_link_libraries(ui_live_rate PRIVATE app_lib)
  set_target_properties(ui_live_rate PROPERTIES AUTOMOC ON RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
  starbench_compile_options(ui_live_rate)
endif()
# The capture view: its logic without a window, and the widgets on the simulated bench.
starbench_qtest(ui_capture_logic_test ui SOURCES ui/capture_logic_test.cpp LIBS ui)
starbench_qtest(ui_capture_view_test ui SOURCES ui/capture_view_test.cpp LIBS app_lib)
