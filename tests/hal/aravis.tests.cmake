# The GenICam camera backend (hal/camera genicam_*, docs/CAMERA.md) through Aravis. Included
# from tests/CMakeLists.txt: paths are relative to tests/. Every test with a fake camera on
# 127.0.0.1 holds the aravis_loopback lock: only one fake can own the GVCP port at a time.

function(starbench_aravis_gtest name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/hal)
  target_compile_definitions(${name} PRIVATE STARBENCH_ARV_FAKE_CAMERA="${ARV_FAKE_GV_CAMERA}")
  starbench_compile_options(${name})
  gtest_discover_tests(${name} PROPERTIES LABELS "aravis" RESOURCE_LOCK aravis_loopback TIMEOUT 120
    DISCOVERY_TIMEOUT 30)
endfunction()

# Pixel unpacking, the device-clock map and the configuration: no camera.
starbench_gtest(hal_genicam_unit_tests unit SOURCES hal/genicam_unit_test.cpp LIBS hal_genicam)
# The stock fake camera process: the conformance suite, then the other cases (a separate
# program, since the suite's camera lives as long as its program).
starbench_aravis_gtest(hal_genicam_conformance_tests
  SOURCES hal/genicam_conformance_test.cpp hal/genicam_fake.cpp
  LIBS hal_genicam hal_conformance hal_sim PkgConfig::ARAVIS)
starbench_aravis_gtest(hal_genicam_process_tests
  SOURCES hal/genicam_process_test.cpp hal/genicam_fake.cpp
  LIBS hal_genicam hal_conformance hal_sim PkgConfig::ARAVIS)
# The in-process fake camera rendering a star: conformance and centroids against truth.
starbench_aravis_gtest(hal_genicam_star_tests
  SOURCES hal/genicam_star_test.cpp hal/genicam_fake.cpp
  LIBS hal_genicam hal_conformance hal_sim core_spots PkgConfig::ARAVIS)
# The hardware trigger and packet resends, each test with an in-process fake of its own.
starbench_aravis_gtest(hal_genicam_link_tests
  SOURCES hal/genicam_link_test.cpp hal/genicam_fake.cpp
  LIBS hal_genicam hal_sim core_spots PkgConfig::ARAVIS)
# te-single end to end: starbench on the shipped genicam bench, the camera in this program.
starbench_aravis_gtest(app_genicam_e2e_tests
  SOURCES app/genicam_e2e_test.cpp hal/genicam_fake.cpp
  LIBS hal_genicam hal_sim PkgConfig::ARAVIS)
target_compile_definitions(app_genicam_e2e_tests PRIVATE STARBENCH_EXECUTABLE="$<TARGET_FILE:starbench>"
  STARBENCH_BENCHES_DIR="${PROJECT_SOURCE_DIR}/resources/benches")
add_dependencies(app_genicam_e2e_tests starbench)
# The "genicam" star sensor's keys in a bench file.
starbench_gtest(app_genicam_bench_config_tests unit SOURCES app/genicam_bench_config_test.cpp LIBS app_lib)
# The live view's acquisition on the in-process star-rendering fake (offscreen QtTest).
starbench_qtest(ui_genicam_live_test aravis SOURCES ui/genicam_live_test.cpp hal/genicam_fake.cpp
  LIBS ui hal_genicam hal_sim PkgConfig::ARAVIS)
target_include_directories(ui_genicam_live_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/hal)
target_compile_definitions(ui_genicam_live_test PRIVATE STARBENCH_ARV_FAKE_CAMERA="${ARV_FAKE_GV_CAMERA}")
set_tests_properties(ui_genicam_live_test PROPERTIES RESOURCE_LOCK aravis_loopback)
