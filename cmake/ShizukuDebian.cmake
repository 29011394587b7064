# `cpack -G DEB` in a build folder (or `ninja package`): one shizuku_<version>_<arch>.deb with the
# libraries, applications, headers, CMake package, tutorials, plot scripts, the Python reader
# (on python3's path through a .pth file) and shizukuRender, installed under /usr.
#
# Depends: the shared libraries the binaries link (dpkg-shlibdeps finds them), the -dev packages
# the CMake package's find_dependency() calls need (a plugin builds against it), and numpy for the
# reader. Recommends what the tutorials use beyond that (a compiler for plugins, matplotlib for
# the plots); Suggests ParaView and xvfb for shizukuRender.
install(CODE "file(WRITE \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/lib/python3/dist-packages/shizuku.pth\"
  \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_DATADIR}/shizuku/python\\n\")")

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME shizuku)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT "Shizuku developers <shizuku@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "SPH framework for free surfaces and contact discontinuities")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libyaml-cpp-dev, libfmt-dev, libspdlog-dev, python3, python3-numpy")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "cmake, g++, python3-matplotlib")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "paraview, xvfb")
include(CPack)
