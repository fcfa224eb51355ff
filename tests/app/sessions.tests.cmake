# The session file end to end: kills at every write, and files changed outside StarBench.
# SIGKILL at every file write of a run and of `analyze --save`, through a preloaded write counter.
add_library(starbench_kill_at_write MODULE support/kill_at_write.cpp)
target_link_libraries(starbench_kill_at_write PRIVATE ${CMAKE_DL_LIBS})
starbench_compile_options(starbench_kill_at_write)
starbench_qtest(app_session_kill_e2e_test e2e TIMEOUT 900 SOURCES app/session_kill_e2e_test.cpp
  LIBS Qt6::Core SQLite::SQLite3)
target_compile_definitions(app_session_kill_e2e_test PRIVATE STARBENCH_EXECUTABLE="$<TARGET_FILE:starbench>"
  STARBENCH_KILL_AT_WRITE_LIBRARY="$<TARGET_FILE:starbench_kill_at_write>")
add_dependencies(app_session_kill_e2e_test starbench starbench_kill_at_write)
# verify and resume on sessions changed outside StarBench.
starbench_qtest(app_session_integrity_e2e_test e2e SOURCES app/session_integrity_e2e_test.cpp LIBS Qt6::Core SQLite::SQLite3)
target_compile_definitions(app_session_integrity_e2e_test PRIVATE STARBENCH_EXECUTABLE="$<TARGET_FILE:starbench>")
add_dependencies(app_session_integrity_e2e_test starbench)
# The captures CSV carries every exported column of the captures' column table.
starbench_qtest(app_session_export_columns_test unit SOURCES app/session_export_columns_test.cpp LIBS app_lib)
