# Scans every source of each layer for includes the layer may not use. The compiler
# already refuses "<layer>/..." headers of layers a target does not link; this catches
# third-party headers that sit on shared system include paths.
#
#   hal/api  : no Qt, no Qwt, no OpenCV, no libmodbus, no other StarBench layer
#   core     : Qt Core at most; no Widgets, Gui, Qwt, libmodbus; no ui/, app/, hal backends
#   hal/sim  : no Qt Widgets, Qwt, libmodbus; no ui/, app/; of core only the maths it
#              links (units, geometry, spots), never sessions, runs, plans or campaigns
#   hal/modbus: no Qt Widgets, Qwt; no ui/, app/
#   ui       : no libmodbus, no hal backends, no app/
#   (the hal backends: sim, modbus, remote, replay, camera, telemetry; hal/api and
#   hal/files, the bounded file reads, are not backends)
#   libpq    : only core/archive, the lab archive's client (no other layer, and no other
#              core area, talks to PostgreSQL)
cmake_minimum_required(VERSION 3.25)

set(widget_like "#include[ \t]*[<\"](Qt(Widgets|Gui)/|QWidget|QMainWindow|QApplication|QPainter|QImage|QLabel|qwt_)")
set(modbus "#include[ \t]*[<\"](modbus|modbus/)")
set(any_qt "#include[ \t]*[<\"](Q[A-Z]|Qt[A-Za-z]*/|qwt_)")
set(backends "#include[ \t]*\"hal/(sim|modbus|remote|replay|camera|telemetry)/")
set(libpq "#include[ \t]*[<\"](libpq-fe|libpq/|postgresql/|pg_config)")

set(rules
  "hal/api@${any_qt}@Qt or Qwt"
  "hal/api@${modbus}@libmodbus"
  "hal/api@#include[ \t]*\"(core|ui|app)/@another StarBench layer"
  "core@${widget_like}@Qt Widgets, Qt Gui or Qwt"
  "core@${modbus}@libmodbus"
  "core@${backends}@a device backend"
  "core@#include[ \t]*\"(ui|app)/@the ui or app layer"
  "hal/sim@${widget_like}@Qt Widgets, Qt Gui or Qwt"
  "hal/sim@${modbus}@libmodbus"
  "hal/sim@#include[ \t]*\"(ui|app)/@the ui or app layer"
  "hal/sim@#include[ \t]*\"core/(analysis|archive|campaign|imageio|plan|run|session)/@a core area beyond its maths (units, geometry, spots)"
  "hal/modbus@${widget_like}@Qt Widgets, Qt Gui or Qwt"
  "hal/modbus@#include[ \t]*\"(ui|app)/@the ui or app layer"
  "ui@${modbus}@libmodbus"
  "ui@${backends}@a device backend"
  "ui@#include[ \t]*\"app/@the app layer"
  "hal@${libpq}@libpq"
  "ui@${libpq}@libpq"
  "app@${libpq}@libpq"
  "core@${libpq}@libpq (only core/archive may)@core/archive")

set(violations "")
foreach(rule IN LISTS rules)
  string(REPLACE "@" ";" parts "${rule}")
  list(GET parts 0 layer)
  list(GET parts 1 pattern)
  list(GET parts 2 what)
  list(LENGTH parts fields)
  set(exempt "")
  if(fields GREATER 3)
    list(GET parts 3 exempt)  # a folder of the layer the rule does not cover
  endif()
  file(GLOB_RECURSE files "${SOURCE_DIR}/${layer}/*.h" "${SOURCE_DIR}/${layer}/*.cpp")
  foreach(f IN LISTS files)
    if(exempt AND f MATCHES "^${SOURCE_DIR}/${exempt}/")
      continue()
    endif()
    file(STRINGS "${f}" lines REGEX "${pattern}")
    foreach(line IN LISTS lines)
      file(RELATIVE_PATH rel "${SOURCE_DIR}" "${f}")
      list(APPEND violations "${rel}: ${layer} may not include ${what}: ${line}")
    endforeach()
  endforeach()
endforeach()

if(violations)
  list(JOIN violations "\n  " text)
  message(FATAL_ERROR "layering violations:\n  ${text}")
endif()
message(STATUS "layering rules hold")
