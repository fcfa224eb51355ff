# The Debian package of the workstation (cpack -G DEB in the build folder).
# Qwt for Qt6 is not packaged by Debian 12, so the package ships the library it was
# built against, in a private folder the executable's RPATH points at.
if(Qwt_LIBRARY_REAL AND NOT Qwt_LIBRARY_REAL MATCHES "^/usr/")
  get_filename_component(_qwt_dir "${Qwt_LIBRARY_REAL}" DIRECTORY)
  file(GLOB _qwt_files "${_qwt_dir}/libqwt.so.*")
  install(FILES ${_qwt_files} DESTINATION lib/starbench)
  set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS_PRIVATE_DIRS "${_qwt_dir}")
endif()

set(CPACK_GENERATOR "DEB")
set(CPACK_PACKAGE_NAME "starbench")
set(CPACK_PACKAGE_VENDOR "StarBench")
set(CPACK_PACKAGE_CONTACT "StarBench maintainers")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
set(CPACK_PACKAGE_INSTALL_DIRECTORY "starbench")
set(CPACK_PACKAGING_INSTALL_PREFIX "/usr")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION "science")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libqt6svg6")
set(CPACK_RESOURCE_FILE_LICENSE "${PROJECT_SOURCE_DIR}/LICENSE")
include(CPack)
