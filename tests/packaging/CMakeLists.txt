# Packaging (label package): the desktop entry, the MIME type and the AppStream metainfo are
# valid (packaging/check-desktop-files.sh); the DEB is built from this build, checked,
# unpacked into a scratch root and run from there (packaging/test-deb.sh, also slow).
add_test(NAME desktop_files
  COMMAND bash ${PROJECT_SOURCE_DIR}/packaging/check-desktop-files.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(desktop_files PROPERTIES LABELS package TIMEOUT 60 SKIP_RETURN_CODE 77)
if(HEW_BUILD_GUI AND TARGET hew_gui)
  add_test(NAME deb_package
    COMMAND bash ${PROJECT_SOURCE_DIR}/packaging/test-deb.sh ${PROJECT_BINARY_DIR})
  set_tests_properties(deb_package PROPERTIES LABELS "package;slow" TIMEOUT 300
    SKIP_RETURN_CODE 77 ENVIRONMENT "DISPLAY=")
endif()
