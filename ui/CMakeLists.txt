# The workstation's widgets: the only layer with Qt Widgets and Qwt.
# Sources: every .cpp/.h below ui/, one folder per part of the window.
file(GLOB_RECURSE ui_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp" "${CMAKE_CURRENT_SOURCE_DIR}/*.h")
starbench_library(ui ui ${CMAKE_CURRENT_SOURCE_DIR} SOURCES ${ui_sources})
target_link_libraries(ui PUBLIC core Qt6::Widgets Qt6::Concurrent Qwt::Qwt)
set_target_properties(ui PROPERTIES AUTOMOC ON)
