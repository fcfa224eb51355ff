# The guided test wizards (ui/wizard), clicked through on the simulated bench and
# compared with the real `starbench run`.
starbench_qtest(ui_wizard_test ui TIMEOUT 180 SOURCES ui/wizard_test.cpp LIBS app_lib)
target_compile_definitions(ui_wizard_test PRIVATE STARBENCH_EXECUTABLE="$<TARGET_FILE:starbench>")
add_dependencies(ui_wizard_test starbench)
# The run page's live analysis, the closing analysis off the UI thread, the plan map.
starbench_qtest(ui_wizard_live_test ui TIMEOUT 120 SOURCES ui/wizard_live_test.cpp LIBS app_lib)
target_compile_definitions(ui_wizard_live_test PRIVATE STARBENCH_EXECUTABLE="$<TARGET_FILE:starbench>")
