# The measurement engine: units, geometry, spots, analyses, plans, sessions, runs and campaigns.
# Pure C++ (Eigen); sees the device interfaces, never a backend, Qt Widgets or Modbus.
#
# One static library per area, so an area builds and tests on its own; `core` is the
# layer's one target that everything above links. Sources are every .cpp of the area's
# folder.
function(core_area name)
  cmake_parse_arguments(ARG "" "" "DEPENDS;PRIVATE" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp")
  add_library(core_${name} STATIC ${sources})
  target_link_libraries(core_${name} PRIVATE ${ARG_PRIVATE})
  set_target_properties(core_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  starbench_publish_headers(core_${name} core ${CMAKE_CURRENT_SOURCE_DIR} PUBLIC)
  starbench_compile_options(core_${name})
  target_link_libraries(core_${name} PUBLIC Eigen3::Eigen ${ARG_DEPENDS})
endfunction()

core_area(units)
# The one strict reader of JSON configuration files, and the tables of enum names. Qt Core
# types are in its headers; hal backends (modbus, replay) link it too.
core_area(json DEPENDS Qt6::Core hal_files)
core_area(geometry DEPENDS core_units)
# The estimators' names are a json::EnumNames table (header only).
core_area(spots DEPENDS core_units core_json)
core_area(analysis DEPENDS core_units core_geometry core_spots)
core_area(imageio DEPENDS core_spots)
# Plans and run options serialise through Qt Core's JSON; sessions keep SQLite and the
# digest (SHA-256 from OpenSSL's libcrypto, which uses the CPU's SHA instructions) inside
# their implementation.
core_area(plan DEPENDS core_geometry core_json hal PRIVATE Qt6::Core)
core_area(session DEPENDS core_units PRIVATE SQLite::SQLite3 OpenSSL::Crypto Qt6::Core)
core_area(run DEPENDS core_plan core_json core_session core_spots core_geometry hal PRIVATE Qt6::Core)
core_area(campaign DEPENDS core_analysis core_json core_plan core_session core_run PRIVATE Qt6::Core)
# The lab archive (PostgreSQL through libpq, kept inside its implementation). Not part of
# `core`: only what talks to the archive (app_lib, its tests) links it.
core_area(archive DEPENDS core_session hal PRIVATE PkgConfig::LIBPQ)
# Readers only: no OpenCV or cfitsio type appears in core/imageio headers.
target_link_libraries(core_imageio PRIVATE opencv_core opencv_imgcodecs PkgConfig::CFITSIO)

add_library(core INTERFACE)
target_link_libraries(core INTERFACE core_units core_geometry core_spots core_analysis
  core_json core_imageio core_plan core_session core_run core_campaign hal)
