# The clang fuzz build (preset "fuzz"): only the libraries the fuzz targets need.
include(fuzz_targets.cmake)
