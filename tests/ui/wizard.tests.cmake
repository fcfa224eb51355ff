# The guided test wizards (ui/wizard), clicked through on the simulated bench and
# compared with the real `starbench run`.
starbench_qtest(ui_wizard_test ui TIMEOUT 180 SOURCES ui/wizard_test.cpp LIBS app_lib)
target_compile_definitions(ui_wizard_test PRIVATE STARBENCH_EXECUTABLE="$<TARGET_FILE:starbench>")
add_dependencies(ui_wizard_test starbench)
# The run page's live analysis, the closing analysis off the UI thread, the plan map.
starbench_qtest(ui_wizard_live_test ui TIMEOUT 120 SOURCES ui/wizard_live_test.cpp LIBS app_lib)
target_compile_definitions(ui_wizard_live_test PRIVATE STARBENCH_EXECUTABLE="$<TARGET_FILE:starbench>")
# The windows at a laptop's and a desktop's screen size (the offscreen platform's screen
# from tests/ui/screens/): the wizard's pages, the results table, the lab plot, the
# reviewer side by side.
add_executable(ui_layout_test ui/layout_test.cpp)
target_link_libraries(ui_layout_test PRIVATE app_lib Qt6::Test)
set_target_properties(ui_layout_test PROPERTIES AUTOMOC ON)
starbench_compile_options(ui_layout_test)
target_compile_definitions(ui_layout_test PRIVATE STARBENCH_EXECUTABLE="$<TARGET_FILE:starbench>")
add_dependencies(ui_layout_test starbench)
foreach(screen 1366x768 1920x1080)
  add_test(NAME ui_layout_test_${screen} COMMAND ui_layout_test)
  set_tests_properties(ui_layout_test_${screen} PROPERTIES LABELS ui TIMEOUT 180 ENVIRONMENT
    "QT_QPA_PLATFORM=offscreen:configfile=${CMAKE_CURRENT_SOURCE_DIR}/ui/screens/${screen}.json;STARBENCH_TEST_SCREEN=${screen}")
endforeach()
# The wizard's memory (isolated settings), the proposed report name, the micro-step as an angle.
starbench_qtest(ui_wizard_memory_test ui TIMEOUT 120 SOURCES ui/wizard_memory_test.cpp LIBS app_lib)
target_compile_definitions(ui_wizard_memory_test PRIVATE STARBENCH_EXECUTABLE="$<TARGET_FILE:starbench>")
# The bench check on a star sensor heard through its telemetry: an attitude for a self-test,
# a link losing more than the set share of frames refused; the setting.
starbench_qtest(ui_wizard_link_test ui TIMEOUT 120 SOURCES ui/wizard_link_test.cpp LIBS app_lib)
# The unit model's specification file (resources/specs, or the lab's folder) judging a run.
starbench_qtest(ui_wizard_specification_test ui TIMEOUT 120 SOURCES ui/wizard_specification_test.cpp LIBS app_lib)
target_compile_definitions(ui_wizard_specification_test PRIVATE STARBENCH_EXECUTABLE="$<TARGET_FILE:starbench>")
# The equipment by archive registry entry: an expired or unknown item refused at the wizard's
# bench check, an allowed run recording what `starbench run` records; a PostgreSQL 15 cluster
# the test starts itself.
starbench_qtest(ui_wizard_equipment_test db TIMEOUT 180 SOURCES ui/wizard_equipment_test.cpp LIBS app_lib)
target_include_directories(ui_wizard_equipment_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(ui_wizard_equipment_test PRIVATE STARBENCH_EXECUTABLE="$<TARGET_FILE:starbench>")
add_dependencies(ui_wizard_equipment_test starbench)
# The operator flow: the sign-in recorded in the session and the report's signature block
# (the PDF rendered by pdftoppm), the unit's folders, the step list, the next-unit loop and
# File > Resume with the checks of `starbench run --resume`.
starbench_qtest(ui_operator_flow_test ui TIMEOUT 180 SOURCES ui/operator_flow_test.cpp LIBS app_lib)
target_compile_definitions(ui_operator_flow_test PRIVATE STARBENCH_EXECUTABLE="$<TARGET_FILE:starbench>")
add_dependencies(ui_operator_flow_test starbench)
# A technician's scripted day in the window: sign in, three units with Next unit (one
# failing its limit), an aborted run resumed from File > Resume, the reports written.
starbench_qtest(ui_technician_day_test ui TIMEOUT 180 SOURCES ui/technician_day_test.cpp LIBS app_lib)
target_compile_definitions(ui_technician_day_test PRIVATE STARBENCH_EXECUTABLE="$<TARGET_FILE:starbench>")
