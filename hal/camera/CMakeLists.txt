# A bench camera as the star sensor, through OpenCV's VideoCapture (V4L2, GStreamer,
# files, image sequences). OpenCV stays private: no type of its appears in a header.
# It also holds the GenICam camera's configuration (genicam_config), which has no Aravis.
find_package(OpenCV 4 REQUIRED COMPONENTS core videoio)
starbench_library(hal_camera hal/camera ${CMAKE_CURRENT_SOURCE_DIR}
  SOURCES
    camera_capture.cpp camera_config.cpp camera_star_sensor.cpp frame_conversion.cpp genicam_config.cpp)
target_link_libraries(hal_camera PUBLIC hal core_json PRIVATE opencv_core opencv_videoio)

# A GenICam camera (GigE Vision, USB3 Vision) as the star sensor, through Aravis's C API.
# Aravis and glib stay private: no type of theirs appears in a header. Windows are cut
# with hal_camera's frame_conversion; the configuration (genicam_config, no Aravis) is
# hal_camera's too, so the bench-file parser needs no Aravis.
starbench_library(hal_genicam hal/camera ${CMAKE_CURRENT_SOURCE_DIR}
  SOURCES genicam_device.cpp genicam_pixels.cpp genicam_star_sensor.cpp)
target_link_libraries(hal_genicam PUBLIC hal hal_camera PRIVATE PkgConfig::ARAVIS)
