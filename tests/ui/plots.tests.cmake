# The live plots.
starbench_qtest(ui_centroid_plot_test ui SOURCES ui/centroid_plot_test.cpp LIBS ui)
starbench_qtest(ui_plot_interaction_test ui SOURCES ui/plot_interaction_test.cpp LIBS ui)
starbench_qtest(ui_sensitivity_plots_test ui SOURCES ui/sensitivity_plots_test.cpp LIBS ui)
starbench_qtest(ui_rate_plots_test ui SOURCES ui/rate_plots_test.cpp LIBS ui)
starbench_qtest(ui_thermal_plots_test ui SOURCES ui/thermal_plots_test.cpp LIBS ui)
