# The workstation's widgets: the only layer with Qt Widgets and Qwt.
starbench_library(ui ui ${CMAKE_CURRENT_SOURCE_DIR}
  SOURCES
    jog/jog_controller.cpp jog/jog_controller.h
    jog/jog_panel.cpp jog/jog_panel.h
    liveview/frame_preview.cpp liveview/frame_preview.h
    liveview/live_acquisition.cpp liveview/live_acquisition.h
    liveview/live_view_widget.cpp liveview/live_view_widget.h
    log/event_log.cpp log/event_log.h
    log/log_panel.cpp log/log_panel.h
    mainwindow/device_panel.cpp mainwindow/device_panel.h
    mainwindow/main_window.cpp mainwindow/main_window.h
    planner/detector_map_widget.cpp planner/detector_map_widget.h
    plots/centroid_plot.cpp plots/centroid_plot.h)
target_link_libraries(ui PUBLIC core Qt6::Widgets Qt6::Concurrent Qwt::Qwt)
set_target_properties(ui PROPERTIES AUTOMOC ON)
