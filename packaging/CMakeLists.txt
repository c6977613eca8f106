# Installation extras and the Debian package (CPack DEB):
#   cmake --install build --prefix /tmp/hew-root      # a staged install
#   cd build && cpack -G DEB                           # handeye-workbench_0.1.0_amd64.deb
include(GNUInstallDirs)
install(FILES io.github.handeye_workbench.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)

set(CPACK_GENERATOR "DEB")
set(CPACK_PACKAGE_NAME "handeye-workbench")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_VENDOR "HandEye Workbench")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Hand-eye and robot-world calibration workbench (Qt6/VTK GUI, headless reports)")
set(CPACK_PACKAGE_CONTACT "HandEye Workbench maintainers <maintainers@handeye-workbench.invalid>")
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${CPACK_PACKAGE_CONTACT}")
set(CPACK_DEBIAN_PACKAGE_SECTION "science")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
# Library dependencies are read from the binary (dpkg-shlibdeps); Mesa's EGL and llvmpipe
# are loaded at run time by libglvnd, so they are named explicitly.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libegl-mesa0, libgl1-mesa-dri")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "xvfb")
set(CPACK_PACKAGE_INSTALL_DIRECTORY "handeye-workbench")
set(CPACK_STRIP_FILES ON)
include(CPack)
