# Installation layout and the Debian package (cpack -G DEB from the build tree).
set(_share ${CMAKE_INSTALL_DATADIR})

# Read-only data, found at run time from <prefix>/share/sitewalk (core/types/data_paths).
install(DIRECTORY ${PROJECT_SOURCE_DIR}/resources ${PROJECT_SOURCE_DIR}/regulations
        DESTINATION ${SITEWALK_DATA_SUBDIR})

# Desktop integration.
install(FILES org.sitewalk.SiteWalk.desktop DESTINATION ${_share}/applications)
install(FILES org.sitewalk.SiteWalk.metainfo.xml DESTINATION ${_share}/metainfo)
install(FILES icons/sitewalk.svg DESTINATION ${_share}/icons/hicolor/scalable/apps
        RENAME org.sitewalk.SiteWalk.svg)
foreach(size 16 24 32 48 64 128 256)
  install(FILES icons/sitewalk-${size}.png DESTINATION ${_share}/icons/hicolor/${size}x${size}/apps
          RENAME org.sitewalk.SiteWalk.png)
endforeach()

# CPack: a .deb whose dependencies dpkg-shlibdeps computes from the binaries.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME sitewalk)
set(CPACK_PACKAGE_VENDOR "The SiteWalk developers")
set(CPACK_PACKAGE_CONTACT "SiteWalk developers <dev@sitewalk.example.org>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Construction-site safety inspection console for the Unitree Go2")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "xvfb, qt6-translations-l10n")  # Qt's own words in Spanish
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "ollama")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_PACKAGE_FILE_NAME "sitewalk_${PROJECT_VERSION}+git${SITEWALK_GIT_HASH}_amd64")
# ...and cpack renames it with the hash at packaging time (a tree configured once and
# built many times would otherwise name every package after the first commit).
configure_file(cpack_project_config.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/cpack_project_config.cmake @ONLY)
set(CPACK_PROJECT_CONFIG_FILE ${CMAKE_CURRENT_BINARY_DIR}/cpack_project_config.cmake)
include(CPack)
