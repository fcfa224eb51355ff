# Simulated backends of every HAL interface, coupled through one SimWorld.
starbench_library(hal_sim hal/sim ${CMAKE_CURRENT_SOURCE_DIR}
  SOURCES
    alias_table.cpp axis_motion.cpp background_model.cpp chamber_response.cpp environment_drift.cpp sim_bench.cpp
    sim_clock.cpp sim_config.cpp sim_devices.cpp sim_profile.cpp sim_world.cpp
    sim_world_attitude.cpp spot_renderer.cpp table_motion.cpp table_wander.cpp)
# Only the maths it simulates with: the bench geometry and star layouts, and the centroid
# estimators its star sensor uses, and core/json's reader for profile files; never the
# sessions, runs or campaigns of core.
target_link_libraries(hal_sim PUBLIC hal core_geometry Qt6::Core PRIVATE core_spots core_json)
