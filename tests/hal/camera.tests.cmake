# The camera star sensor (hal/camera) on VideoCapture's image-sequence backend: frames
# the tests write with OpenCV into a temporary folder. No camera needed.
file(GLOB hal_camera_test_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/hal/camera_*_test.cpp")
list(REMOVE_ITEM hal_camera_test_sources "${CMAKE_CURRENT_SOURCE_DIR}/hal/camera_bench_config_test.cpp")
starbench_gtest(hal_camera_tests unit SOURCES ${hal_camera_test_sources} LIBS hal_camera hal_conformance core_spots)
target_link_libraries(hal_camera_tests PRIVATE opencv_core opencv_imgcodecs)
# The camera backend in a bench configuration, through the composition root.
starbench_qtest(app_camera_bench_config_test unit SOURCES hal/camera_bench_config_test.cpp LIBS app_lib)
target_link_libraries(app_camera_bench_config_test PRIVATE opencv_core opencv_imgcodecs)
