# Icon, desktop entry, MIME type and the sample sessions of projects/ (installed so that the first
# command of the README works from an installed package too).
include(GNUInstallDirs)
install(FILES handeye-workbench.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES handeye-workbench.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
# The session MIME type (application/x-handeye-workbench-session). Debian's shared-mime-info
# and desktop-file-utils update their caches by dpkg triggers: the DEB needs no scripts.
install(FILES mime/handeye-workbench.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/projects/ DESTINATION ${CMAKE_INSTALL_DATADIR}/handeye-workbench/projects
        PATTERN "*.py" EXCLUDE PATTERN "__pycache__" EXCLUDE)
# The reference robot-side pose server (README "Robot pose server protocol").
install(DIRECTORY robot-server DESTINATION ${CMAKE_INSTALL_DATADIR}/handeye-workbench
        PATTERN "__pycache__" EXCLUDE)
