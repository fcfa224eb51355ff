# Helpers that give every StarBench target the same build rules and enforce the layering.
#
# Each layer's headers are reached as "<layer>/<path>.h" only through an include root that
# the layer publishes, so a target sees exactly the headers of the targets it links:
# a file in core/ that writes #include "ui/..." fails to compile. tests/layering adds a
# scan for the includes a compiler cannot catch (Qt Widgets, Qwt, libmodbus outside their layers).

set(STARBENCH_INCLUDE_ROOTS "${CMAKE_BINARY_DIR}/include-roots")

# starbench_publish_headers(<target> <name> <source-dir> [PUBLIC|INTERFACE])
#   Makes <source-dir> visible to <target>'s users as "<name>/...".
function(starbench_publish_headers target name source_dir scope)
  string(REPLACE "/" "_" root_name "${name}")
  set(root "${STARBENCH_INCLUDE_ROOTS}/${root_name}")
  get_filename_component(link_parent "${root}/${name}" DIRECTORY)
  file(MAKE_DIRECTORY "${link_parent}")
  file(CREATE_LINK "${source_dir}" "${root}/${name}" SYMBOLIC)
  target_include_directories(${target} ${scope} "$<BUILD_INTERFACE:${root}>")
endfunction()

function(starbench_compile_options target)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
      -Wno-sign-conversion)
    if(STARBENCH_WARNINGS_AS_ERRORS)
      target_compile_options(${target} PRIVATE -Werror)
    endif()
  endif()
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    # No fused multiply-add where the source has a multiply and an add: gcc in ISO mode
    # does not contract either, so both compilers give the same figures to the last bit.
    target_compile_options(${target} PRIVATE -ffp-contract=off)
  endif()
endfunction()

# starbench_library(<target> <name> <source-dir> SOURCES ...)
function(starbench_library target name source_dir)
  cmake_parse_arguments(ARG "" "" "SOURCES" ${ARGN})
  add_library(${target} STATIC ${ARG_SOURCES})
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  starbench_publish_headers(${target} ${name} ${source_dir} PUBLIC)
  starbench_compile_options(${target})
endfunction()
