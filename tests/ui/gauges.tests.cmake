# The lab gauges of the device panel and the jog's dials and knobs, offscreen on simulated
# benches built by the application's composition root.
starbench_qtest(ui_gauges_lab_test ui SOURCES ui/gauges_lab_test.cpp LIBS app_lib)
starbench_qtest(ui_jog_dials_test ui SOURCES ui/jog_dials_test.cpp LIBS app_lib)
