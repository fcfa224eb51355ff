# The session reviewer on sessions the real starbench records into a temporary folder.
starbench_qtest(ui_reviewer_test ui TIMEOUT 180 SOURCES ui/reviewer_test.cpp ui/reviewer_sessions.cpp LIBS ui SQLite::SQLite3)
target_compile_definitions(ui_reviewer_test PRIVATE STARBENCH_EXECUTABLE="$<TARGET_FILE:starbench>")
add_dependencies(ui_reviewer_test starbench)
# The reviewer's Archive source against a PostgreSQL 15 cluster the test starts itself.
starbench_qtest(ui_reviewer_archive_test ui TIMEOUT 180 SOURCES ui/reviewer_archive_test.cpp ui/reviewer_sessions.cpp
  LIBS ui SQLite::SQLite3)
target_include_directories(ui_reviewer_archive_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(ui_reviewer_archive_test PRIVATE STARBENCH_EXECUTABLE="$<TARGET_FILE:starbench>")
add_dependencies(ui_reviewer_archive_test starbench)
# The reviewer's timeline of a wizard's run on the virtual clock (a dropped frame, a pause, the lab).
starbench_qtest(ui_session_timeline_test ui TIMEOUT 180 SOURCES ui/session_timeline_test.cpp LIBS app_lib)
target_compile_definitions(ui_session_timeline_test PRIVATE STARBENCH_EXECUTABLE="$<TARGET_FILE:starbench>")
