# Installation layout and CPack: `cpack -G DEB` in a build folder makes adit_<version>_<arch>.deb
# with the two programs, the desktop entry, the icon, the AppStream metainfo and the
# sample scenarios, and with the Debian packages it needs at run time as its Depends.
include(GNUInstallDirs)

if(ADIT_BUILD_GUI)
  install(FILES ${PROJECT_SOURCE_DIR}/packaging/adit-studio.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
  install(FILES ${PROJECT_SOURCE_DIR}/packaging/io.github.adit.Studio.metainfo.xml
          DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
  install(FILES ${PROJECT_SOURCE_DIR}/resources/icons/adit-studio.svg
          DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
endif()
install(DIRECTORY ${PROJECT_SOURCE_DIR}/sample_logs/ DESTINATION ${CMAKE_INSTALL_DATADIR}/adit/sample_logs
        FILES_MATCHING PATTERN "*.yaml")

set(CPACK_PACKAGE_NAME adit)
set(CPACK_PACKAGE_VENDOR "The Adit developers")
set(CPACK_PACKAGE_CONTACT "The Adit developers <adit@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_INSTALL_DIRECTORY adit)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_GENERATOR DEB)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
    "Commissioning and mapping workstation for autonomous vehicles in underground mines.\n Engineers load sensor logs, run SLAM and prior-map correction, review and merge\n 2D grid maps and export map packages for the vehicles. Provides the adit command\n line tool and the adit-studio workstation (Qt + VTK).")
# The shared libraries the programs link are found by dpkg-shlibdeps; the packages below
# are what they load at run time without linking: Mesa's OpenGL drivers (VTK view), the
# Qt SVG plugins (icons) and the X11 platform plugin's libraries.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(ADIT_DEB_RUNTIME_DEPENDS "libgl1-mesa-dri, libqt5svg5, libqt5gui5 (>= 5.15), libxkbcommon-x11-0")
set(CPACK_DEBIAN_PACKAGE_DEPENDS "${ADIT_DEB_RUNTIME_DEPENDS}")
include(CPack)
