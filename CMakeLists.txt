cmake_minimum_required(VERSION 3.25)
project(StarBench
  VERSION 0.1.0
  DESCRIPTION "Accuracy test workstation for high-precision star sensors"
  LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

option(STARBENCH_WARNINGS_AS_ERRORS "Treat compiler warnings in StarBench's own code as errors" OFF)
option(STARBENCH_BUILD_TESTS "Build the test suite" ON)
option(STARBENCH_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
# The parsers' fuzz targets as libFuzzer programs (clang; the sanitizer preset "asan",
# installer/fuzz.sh) rather than as corpus replays; tests/fuzz/fuzz_targets.cmake.
option(STARBENCH_BUILD_FUZZERS "Build the fuzz targets as libFuzzer programs (clang)" OFF)

include(StarBenchTargets)

# A compiler cache makes a rebuild in a fresh clone (CI, a second build preset) cheap.
# Paths are hashed relative to the source tree (CCACHE_BASEDIR), so clones share entries.
option(STARBENCH_USE_CCACHE "Compile through ccache when it is installed" ON)
find_program(STARBENCH_CCACHE ccache)
if(STARBENCH_USE_CCACHE AND STARBENCH_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CMAKE_COMMAND};-E;env;CCACHE_BASEDIR=${CMAKE_SOURCE_DIR};CCACHE_NOHASHDIR=1;${STARBENCH_CCACHE}")
endif()

find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets Concurrent Svg Test)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(SQLite3 REQUIRED)
find_package(OpenSSL 3 REQUIRED COMPONENTS Crypto)
find_package(Qwt 6.3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBMODBUS REQUIRED IMPORTED_TARGET libmodbus)
# The lab archive's client (core/archive): libpq, PostgreSQL's C library.
pkg_check_modules(LIBPQ REQUIRED IMPORTED_TARGET libpq)
# Image files (core/imageio): PNG/TIFF through OpenCV imgcodecs, FITS through cfitsio.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgcodecs)
pkg_check_modules(CFITSIO REQUIRED IMPORTED_TARGET cfitsio)
# GenICam cameras (hal/camera genicam_*): Aravis 0.8's C API; its fake camera for the tests.
pkg_check_modules(ARAVIS REQUIRED IMPORTED_TARGET GLOBAL aravis-0.8)
find_program(ARV_FAKE_GV_CAMERA arv-fake-gv-camera-0.8 REQUIRED)

# moc runs only for the targets with QObject classes (ui, app_lib, the QtTest programs).

if(STARBENCH_BUILD_TESTS)
  enable_testing()
endif()

# Layers, in dependency order: hal interfaces <- core <- ui <- app; backends implement hal
# (hal/CMakeLists.txt adds every backend).
add_subdirectory(hal)
add_subdirectory(core)
add_subdirectory(ui)
add_subdirectory(app)
add_subdirectory(resources)
add_subdirectory(installer)

if(STARBENCH_BUILD_TESTS)
  find_package(GTest REQUIRED)
  add_subdirectory(hal/conformance)
  add_subdirectory(tests)
endif()
