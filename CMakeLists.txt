cmake_minimum_required(VERSION 3.22)
project(Shizuku VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
option(SHIZUKU_NATIVE "Optimise for the build machine (-march=native)" ON)
option(SHIZUKU_TESTS "Build the test suite" ON)
if(SHIZUKU_NATIVE)
  add_compile_options($<$<CONFIG:Release>:-march=native>)
endif()
add_compile_options(-Wall -Wextra -Wno-unused-parameter)
# Sanitizers on every target, e.g. -DSHIZUKU_SANITIZE=address,undefined (etc/runSanitizers.sh
# builds the tree so in build-asan/ and runs the tests there). A UBSan report stops the program,
# so that a test fails on it instead of printing and passing.
set(SHIZUKU_SANITIZE "" CACHE STRING "Sanitizers for every target (-fsanitize=...), e.g. address,undefined; empty: none")
if(SHIZUKU_SANITIZE)
  add_compile_options(-fsanitize=${SHIZUKU_SANITIZE} -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${SHIZUKU_SANITIZE})
  if(SHIZUKU_SANITIZE MATCHES "undefined")
    add_compile_options(-fno-sanitize-recover=undefined)
  endif()
endif()

include(GNUInstallDirs)
# Installed binaries find the framework libraries through a RUNPATH relative to themselves (so an
# install prefix can be moved, and a multiarch LIBDIR such as lib/x86_64-linux-gnu works); the
# libraries find each other in their own folder (INSTALL_RPATH in cmake/ShizukuLibrary.cmake).
file(RELATIVE_PATH shizuku_bin_to_lib ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR})
set(CMAKE_INSTALL_RPATH "$ORIGIN/${shizuku_bin_to_lib}")
set(CMAKE_BUILD_RPATH_USE_ORIGIN ON)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

find_package(Eigen3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(OpenMP REQUIRED)
find_package(CLI11 REQUIRED)
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel IOXML)
find_package(PkgConfig REQUIRED)
pkg_check_modules(MUPARSER REQUIRED IMPORTED_TARGET muparser)

include(cmake/ShizukuLibrary.cmake)

add_subdirectory(libraries)
add_subdirectory(applications)
if(SHIZUKU_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# Plot scripts: installed with the binaries, and mirrored in the build tree so that tutorials run
# from either find them at <bin>/../share/shizuku/plot.
file(GLOB plot_scripts ${PROJECT_SOURCE_DIR}/etc/plot/*.py)
install(PROGRAMS ${plot_scripts} DESTINATION ${CMAKE_INSTALL_DATADIR}/shizuku/plot)
file(COPY ${plot_scripts} DESTINATION ${CMAKE_BINARY_DIR}/share/shizuku/plot)

include(cmake/ShizukuPackage.cmake)
