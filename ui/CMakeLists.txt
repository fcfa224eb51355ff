# The workstation's widgets: the only layer with Qt Widgets and Qwt.
# Sources: every .cpp/.h below ui/, one folder per part of the window.
file(GLOB_RECURSE ui_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp" "${CMAKE_CURRENT_SOURCE_DIR}/*.h")
starbench_library(ui ui ${CMAKE_CURRENT_SOURCE_DIR} SOURCES ${ui_sources})
# core_archive: the reviewer's Archive source (docs/ARCHIVE.md).
target_link_libraries(ui PUBLIC core core_archive Qt6::Widgets Qt6::Concurrent Qwt::Qwt)
set_target_properties(ui PROPERTIES AUTOMOC ON)
# English is the source language; resources/translations/starbench_<lang>.ts are compiled
# into the library under :/i18n (`cmake --build ... --target update_translations` refreshes
# them from the sources).
find_package(Qt6 REQUIRED COMPONENTS LinguistTools)
qt_add_translations(ui TS_FILES "${PROJECT_SOURCE_DIR}/resources/translations/starbench_zh_CN.ts"
  RESOURCE_PREFIX /i18n LUPDATE_OPTIONS -no-obsolete -locations none)
