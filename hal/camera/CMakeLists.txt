# A bench camera as the star sensor, through OpenCV's VideoCapture (V4L2, GStreamer,
# files, image sequences). OpenCV stays private: no type of its appears in a header.
find_package(OpenCV 4 REQUIRED COMPONENTS core videoio)
starbench_library(hal_camera hal/camera ${CMAKE_CURRENT_SOURCE_DIR}
  SOURCES
    camera_capture.cpp camera_config.cpp camera_star_sensor.cpp frame_conversion.cpp)
target_link_libraries(hal_camera PUBLIC hal PRIVATE opencv_core opencv_videoio)
