# Finds Qwt (>= 6.2) built for Qt6 and defines the imported target Qwt::Qwt.
#
# Search order:
#   1. a system Qwt built for Qt6 (library qwt-qt6, as Fedora, Arch, vcpkg and Debian
#      unstable ship it);
#   2. the prefix that installer/setup-deps.sh builds:
#      $STARBENCH_DEPS_PREFIX/qwt-6.3.0-qt6, by default ~/.cache/starbench/deps/qwt-6.3.0-qt6.
# Set Qwt_ROOT to point at another prefix. A Qwt built for Qt5 is never accepted.

set(_qwt_prefixes "")
if(DEFINED ENV{STARBENCH_DEPS_PREFIX})
  list(APPEND _qwt_prefixes "$ENV{STARBENCH_DEPS_PREFIX}/qwt-6.3.0-qt6")
endif()
if(DEFINED ENV{HOME})
  list(APPEND _qwt_prefixes "$ENV{HOME}/.cache/starbench/deps/qwt-6.3.0-qt6")
endif()

# 1. System Qwt for Qt6.
find_library(Qwt_LIBRARY NAMES qwt-qt6 qwt6-qt6 NO_CMAKE_ENVIRONMENT_PATH)
if(Qwt_LIBRARY)
  find_path(Qwt_INCLUDE_DIR qwt_plot.h PATH_SUFFIXES qwt-qt6 qt6/qwt qwt6-qt6 qt6/qwt6 qwt6 qwt)
endif()

# 2. The prefix built by the installer.
if(NOT Qwt_LIBRARY OR NOT Qwt_INCLUDE_DIR)
  unset(Qwt_LIBRARY CACHE)
  unset(Qwt_INCLUDE_DIR CACHE)
  find_library(Qwt_LIBRARY NAMES qwt PATHS ${_qwt_prefixes} PATH_SUFFIXES lib NO_DEFAULT_PATH)
  find_path(Qwt_INCLUDE_DIR qwt_plot.h PATHS ${_qwt_prefixes} PATH_SUFFIXES include NO_DEFAULT_PATH)
endif()

if(Qwt_INCLUDE_DIR AND EXISTS "${Qwt_INCLUDE_DIR}/qwt_global.h")
  file(STRINGS "${Qwt_INCLUDE_DIR}/qwt_global.h" _qwt_version_line REGEX "define[ \t]+QWT_VERSION_STR")
  string(REGEX REPLACE ".*\"([0-9.]+)\".*" "\\1" Qwt_VERSION "${_qwt_version_line}")
endif()

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(Qwt
  REQUIRED_VARS Qwt_LIBRARY Qwt_INCLUDE_DIR
  VERSION_VAR Qwt_VERSION
  REASON_FAILURE_MESSAGE "run installer/setup-deps.sh to build Qwt for Qt6, or set Qwt_ROOT")

if(Qwt_FOUND AND NOT TARGET Qwt::Qwt)
  add_library(Qwt::Qwt SHARED IMPORTED)
  set_target_properties(Qwt::Qwt PROPERTIES
    IMPORTED_LOCATION "${Qwt_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${Qwt_INCLUDE_DIR}"
    INTERFACE_COMPILE_DEFINITIONS QWT_DLL)
  target_link_libraries(Qwt::Qwt INTERFACE Qt6::Widgets Qt6::Svg Qt6::Concurrent)
  # The real file behind the symlinks, so the installer can ship it.
  get_filename_component(Qwt_LIBRARY_REAL "${Qwt_LIBRARY}" REALPATH)
endif()
mark_as_advanced(Qwt_LIBRARY Qwt_INCLUDE_DIR)
