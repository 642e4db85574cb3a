# The desktop entry and AppStream metainfo pass Debian's validators.
find_program(DESKTOP_FILE_VALIDATE desktop-file-validate REQUIRED)
find_program(APPSTREAMCLI appstreamcli REQUIRED)
add_test(NAME desktop_entry_is_valid
         COMMAND ${DESKTOP_FILE_VALIDATE} ${PROJECT_SOURCE_DIR}/packaging/org.sitewalk.SiteWalk.desktop)
add_test(NAME appstream_metainfo_is_valid
         COMMAND ${APPSTREAMCLI} validate --no-net --pedantic
                 ${PROJECT_SOURCE_DIR}/packaging/org.sitewalk.SiteWalk.metainfo.xml)

# Installed into a temporary prefix, the CLI finds its data there (not in the source tree)
# and runs a simulated mission.
add_test(NAME installed_cli_runs_a_mission_from_its_prefix
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/installed_mission.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
add_test(NAME version_names_the_built_commit
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/version_names_commit.sh $<TARGET_FILE:sitewalk-cli> ${PROJECT_SOURCE_DIR})
set_tests_properties(desktop_entry_is_valid appstream_metainfo_is_valid installed_cli_runs_a_mission_from_its_prefix
                     version_names_the_built_commit
                     PROPERTIES LABELS "packaging" TIMEOUT 600)
