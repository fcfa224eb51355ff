# The measurement engine: units, geometry, spots, analyses and measurement runs.
# Pure C++ (Eigen); sees the device interfaces, never a backend, Qt Widgets or Modbus.
starbench_library(core core ${CMAKE_CURRENT_SOURCE_DIR}
  SOURCES
    analysis/error_budget.cpp
    analysis/temporal_error.cpp
    geometry/camera_model.cpp
    geometry/turntable_kinematics.cpp
    measure/single_star_te_run.cpp
    spots/window_centroid.cpp
    units/pixel_scale.cpp)
target_link_libraries(core PUBLIC hal Eigen3::Eigen)
