# Recorded frames played back as a star sensor; the sidecar JSON is read by core/json.
starbench_library(hal_replay hal/replay ${CMAKE_CURRENT_SOURCE_DIR}
  SOURCES
    replay_json.cpp replay_manifest.cpp replay_star_sensor.cpp)
target_link_libraries(hal_replay PUBLIC hal core_imageio PRIVATE core_json Qt6::Core)
