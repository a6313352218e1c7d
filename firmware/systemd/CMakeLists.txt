# The systemd unit for rigd (Type=notify with a watchdog), with the install paths filled in.
include(GNUInstallDirs)
set(RV_DOC_DIR "${CMAKE_INSTALL_FULL_DATADIR}/doc/renderview")
set(RV_ETC_DIR "${CMAKE_INSTALL_FULL_SYSCONFDIR}/renderview")
configure_file(rigd.service.in ${CMAKE_CURRENT_BINARY_DIR}/rigd.service @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/rigd.service DESTINATION lib/systemd/system)
install(FILES ${PROJECT_SOURCE_DIR}/rigs/example-field-rig.toml
        DESTINATION ${CMAKE_INSTALL_SYSCONFDIR}/renderview RENAME rig.toml.example)
# The guide the unit's Documentation= names, and the rig-file format it links to.
install(FILES ${PROJECT_SOURCE_DIR}/docs/guides/field-technician.md
        DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/renderview/guides)
install(FILES ${PROJECT_SOURCE_DIR}/docs/formats/rig-config.md
        DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/renderview/formats)
