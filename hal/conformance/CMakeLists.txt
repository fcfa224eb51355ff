# The conformance suites: one per device interface, written once, instantiated by each
# backend's tests (tests/hal/*conformance_test.cpp). Header-only GoogleTest code.
add_library(hal_conformance INTERFACE)
starbench_publish_headers(hal_conformance hal/conformance ${CMAKE_CURRENT_SOURCE_DIR} INTERFACE)
target_link_libraries(hal_conformance INTERFACE hal GTest::gtest)
