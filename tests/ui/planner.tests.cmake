# The planner panel, the device panel and the workstation settings, offscreen.
starbench_qtest(ui_planner_model_test ui SOURCES ui/planner_model_test.cpp LIBS app_lib)
starbench_qtest(ui_planner_panel_test ui SOURCES ui/planner_panel_test.cpp LIBS app_lib)
starbench_qtest(ui_device_panel_test ui SOURCES ui/device_panel_test.cpp LIBS app_lib)
starbench_qtest(ui_settings_test ui SOURCES ui/settings_test.cpp LIBS app_lib)
