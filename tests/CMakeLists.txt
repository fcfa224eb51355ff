# Test conventions: GoogleTest for the pure C++ layers (core, hal), QtTest for ui and app.
# Labels: unit (no devices), sim (on the simulated bench), modbus, ui (offscreen), e2e.
include(GoogleTest)

function(starbench_gtest name label)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})  # "support/..." helpers
  starbench_compile_options(${name})
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 30)
endfunction()

function(starbench_qtest name label)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} Qt6::Test)
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  starbench_compile_options(${name})
  add_test(NAME ${name} COMMAND ${name})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 120)
  endif()
  set_tests_properties(${name} PROPERTIES LABELS ${label} TIMEOUT ${ARG_TIMEOUT}
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
endfunction()

# One test program per core area: every .cpp of tests/core/<area>/.
foreach(area units json geometry spots analysis imageio plan session)
  file(GLOB area_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/core/${area}/*.cpp")
  starbench_gtest(core_${area}_tests unit SOURCES ${area_tests} LIBS core_${area})
endforeach()
# The plan's writer is checked against Qt's own printing of the document.
target_link_libraries(core_plan_tests PRIVATE Qt6::Core)
# The runner's tests drive the simulated bench.
file(GLOB run_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/core/run/*.cpp")
starbench_gtest(core_run_tests sim SOURCES ${run_tests} LIBS core_run hal_sim)
# The campaign analysis is tested on sessions recorded on the simulated bench.
file(GLOB campaign_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/core/campaign/*.cpp")
if(campaign_tests)
  starbench_gtest(core_campaign_tests sim SOURCES ${campaign_tests} LIBS core_campaign core_run hal_sim)
  # The robustness runs start from the paper's profile.
  target_compile_definitions(core_campaign_tests PRIVATE STARBENCH_PROFILES_DIR="${PROJECT_SOURCE_DIR}/resources/profiles")
endif()
# The image-file tests write their fixtures with the same libraries the readers use.
target_link_libraries(core_imageio_tests PRIVATE opencv_core opencv_imgcodecs PkgConfig::CFITSIO)
starbench_gtest(hal_sim_tests sim
  SOURCES hal/axis_motion_test.cpp hal/conformance_sim_test.cpp hal/sim_bench_test.cpp hal/sim_detector_test.cpp
          hal/sim_attitude_test.cpp hal/sim_faults_test.cpp hal/sim_geometry_test.cpp
          hal/sim_profile_test.cpp hal/sim_wander_test.cpp hal/sim_limits_test.cpp
          hal/sim_environment_test.cpp hal/sim_chamber_test.cpp hal/sim_centroid_noise_test.cpp hal/sim_rate_test.cpp
  LIBS hal_sim core_spots core_analysis core_json)
target_link_libraries(hal_sim_tests PRIVATE hal_conformance)
target_compile_definitions(hal_sim_tests PRIVATE STARBENCH_PROFILES_DIR="${PROJECT_SOURCE_DIR}/resources/profiles")
# The replay backend's tests write their frames with the libraries the image readers use.
file(GLOB hal_replay_test_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/hal/replay_*.cpp")
starbench_gtest(hal_replay_tests unit SOURCES ${hal_replay_test_sources} LIBS hal_replay core_json core_spots hal_conformance)
target_link_libraries(hal_replay_tests PRIVATE opencv_core opencv_imgcodecs PkgConfig::CFITSIO)
# The Modbus backends against starbench-simd processes the tests start themselves.
starbench_gtest(hal_modbus_tests modbus
  SOURCES hal/register_codec_test.cpp hal/modbus_conformance_test.cpp hal/modbus_fault_test.cpp
          hal/modbus_instruments_test.cpp hal/modbus_peer_test.cpp hal/modbus_register_map_test.cpp
          hal/modbus_request_framing_test.cpp hal/modbus_rtu_fault_test.cpp hal/modbus_server_limits_test.cpp
          hal/modbus_simd_test.cpp hal/modbus_vendor_turntable_test.cpp hal/modbus_bench_limits_test.cpp
          hal/modbus_chamber_test.cpp
          hal/modbus_simd_process.cpp
  LIBS hal_modbus hal_conformance)
target_compile_definitions(hal_modbus_tests PRIVATE STARBENCH_SIMD_EXECUTABLE="$<TARGET_FILE:starbench-simd>"
  STARBENCH_VENDOR_TURNTABLE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/hal/vendor_turntable")
add_dependencies(hal_modbus_tests starbench-simd)
if(STARBENCH_BUILD_BENCHMARKS)  # Google Benchmark of the Modbus link, not run by ctest: bin/hal_modbus_bench
  find_package(benchmark REQUIRED)
  add_executable(hal_modbus_bench hal/modbus_bench.cpp hal/modbus_simd_process.cpp)
  target_link_libraries(hal_modbus_bench PRIVATE hal_modbus GTest::gtest benchmark::benchmark)
  target_compile_definitions(hal_modbus_bench PRIVATE STARBENCH_SIMD_EXECUTABLE="$<TARGET_FILE:starbench-simd>")
  add_dependencies(hal_modbus_bench starbench-simd)
  starbench_compile_options(hal_modbus_bench)
  set_target_properties(hal_modbus_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
endif()

starbench_qtest(app_options_test unit SOURCES app/options_test.cpp LIBS app_lib)
starbench_qtest(app_result_table_test unit SOURCES app/result_table_test.cpp LIBS app_lib)
starbench_qtest(app_run_event_consumers_test unit SOURCES app/run_event_consumers_test.cpp LIBS app_lib)
starbench_qtest(app_bench_config_test sim SOURCES app/bench_config_test.cpp LIBS app_lib)
starbench_qtest(ui_main_window_smoke_test ui SOURCES ui/main_window_smoke_test.cpp LIBS app_lib)
starbench_qtest(app_headless_e2e_test e2e TIMEOUT 300 SOURCES app/headless_e2e_test.cpp LIBS Qt6::Core)
target_compile_definitions(app_headless_e2e_test PRIVATE STARBENCH_EXECUTABLE="$<TARGET_FILE:starbench>")
add_dependencies(app_headless_e2e_test starbench)
starbench_qtest(app_campaign_e2e_test e2e TIMEOUT 600 SOURCES app/campaign_e2e_test.cpp LIBS Qt6::Core SQLite::SQLite3)
target_compile_definitions(app_campaign_e2e_test PRIVATE STARBENCH_EXECUTABLE="$<TARGET_FILE:starbench>")
add_dependencies(app_campaign_e2e_test starbench)
# Results on benches that are not ideal: a part not analysed, a misaligned sensor, and an
# HSFE recomputed from the exported samples by tests/app/recompute_hsfe.py (numpy).
starbench_qtest(app_robust_result_e2e_test e2e TIMEOUT 600 SOURCES app/robust_result_e2e_test.cpp LIBS Qt6::Core)
target_compile_definitions(app_robust_result_e2e_test PRIVATE STARBENCH_EXECUTABLE="$<TARGET_FILE:starbench>"
  STARBENCH_RECOMPUTE_HSFE="${CMAKE_CURRENT_SOURCE_DIR}/app/recompute_hsfe.py")
add_dependencies(app_robust_result_e2e_test starbench)
starbench_qtest(app_spots_e2e_test e2e SOURCES app/spots_e2e_test.cpp LIBS Qt6::Core)
target_compile_definitions(app_spots_e2e_test PRIVATE STARBENCH_EXECUTABLE="$<TARGET_FILE:starbench>")
add_dependencies(app_spots_e2e_test starbench)
# A bench whose turntable, star simulator and environment are on a starbench-simd it starts.
starbench_qtest(app_bench_modbus_e2e_test modbus SOURCES app/bench_modbus_e2e_test.cpp LIBS Qt6::Core)
target_compile_definitions(app_bench_modbus_e2e_test PRIVATE STARBENCH_EXECUTABLE="$<TARGET_FILE:starbench>"
  STARBENCH_SIMD_EXECUTABLE="$<TARGET_FILE:starbench-simd>")
add_dependencies(app_bench_modbus_e2e_test starbench starbench-simd)
# The unit model's specification judging `starbench run` (resources/specs, $STARBENCH_SPECS_DIR, --spec).
starbench_qtest(app_unit_specification_e2e_test e2e TIMEOUT 300 SOURCES app/unit_specification_e2e_test.cpp LIBS Qt6::Core)
target_compile_definitions(app_unit_specification_e2e_test PRIVATE STARBENCH_EXECUTABLE="$<TARGET_FILE:starbench>")
add_dependencies(app_unit_specification_e2e_test starbench)

# The layering rule, for the includes a compiler cannot catch.
add_test(NAME layering_rules
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/layering/check_layers.cmake)
set_tests_properties(layering_rules PROPERTIES LABELS unit)

# A layer that includes a header of a layer it does not link fails to compile.
add_library(layering_violation_core_includes_ui OBJECT EXCLUDE_FROM_ALL layering/core_includes_ui.cpp)
target_link_libraries(layering_violation_core_includes_ui PRIVATE core)
add_library(layering_violation_core_includes_sim OBJECT EXCLUDE_FROM_ALL layering/core_includes_sim.cpp)
target_link_libraries(layering_violation_core_includes_sim PRIVATE core)
foreach(violation "core_includes_ui@ui/mainwindow/main_window.h" "core_includes_sim@hal/sim/sim_world.h")
  string(REPLACE "@" ";" parts "${violation}")
  list(GET parts 0 name)
  list(GET parts 1 header)
  add_test(NAME layering_${name}_fails_to_compile
    COMMAND ${CMAKE_COMMAND} -DBINARY_DIR=${CMAKE_BINARY_DIR} -DTARGET=layering_violation_${name}
            -DHEADER=${header} -P ${CMAKE_CURRENT_SOURCE_DIR}/layering/expect_compile_failure.cmake)
  set_tests_properties(layering_${name}_fails_to_compile PROPERTIES LABELS unit)
endforeach()

# The Debian package builds and carries what it must.
add_test(NAME package_deb_builds
  COMMAND ${CMAKE_COMMAND} -DBINARY_DIR=${CMAKE_BINARY_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/packaging/check_deb.cmake)
set_tests_properties(package_deb_builds PROPERTIES LABELS e2e TIMEOUT 600 RUN_SERIAL TRUE)

# The analysis plots and the HTML/PDF reports, offscreen.
starbench_qtest(ui_plots_builders_test ui SOURCES ui/plots_builders_test.cpp LIBS ui)
starbench_qtest(ui_report_writers_test ui SOURCES ui/report_writers_test.cpp LIBS ui)

if(STARBENCH_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

# Further test programs, each part's in its own tests/<area>/*.tests.cmake.
file(GLOB part_test_files CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*/*.tests.cmake")
foreach(part_test_file ${part_test_files})
  include(${part_test_file})
endforeach()

# The lab archive against a throw-away PostgreSQL 15 cluster each test starts itself
# (tests/support/pg_cluster.h); skipped, saying why, where PostgreSQL is not installed.
file(GLOB archive_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/core/archive/*.cpp")
starbench_gtest(core_archive_tests db SOURCES ${archive_tests} LIBS core_archive core_session SQLite::SQLite3)
starbench_qtest(app_archive_e2e_test e2e TIMEOUT 300 SOURCES app/archive_e2e_test.cpp LIBS Qt6::Core SQLite::SQLite3)
target_include_directories(app_archive_e2e_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(app_archive_e2e_test PRIVATE STARBENCH_EXECUTABLE="$<TARGET_FILE:starbench>")
add_dependencies(app_archive_e2e_test starbench)
starbench_qtest(app_equipment_check_e2e_test e2e SOURCES app/equipment_check_e2e_test.cpp LIBS Qt6::Core SQLite::SQLite3)
target_include_directories(app_equipment_check_e2e_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(app_equipment_check_e2e_test PRIVATE STARBENCH_EXECUTABLE="$<TARGET_FILE:starbench>")
add_dependencies(app_equipment_check_e2e_test starbench)
