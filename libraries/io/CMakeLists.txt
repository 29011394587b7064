# The .vtp header is parsed with expat (VtpHeaderCheck) before VTK is trusted with the file.
find_package(EXPAT REQUIRED)
# VTK stays a private dependency: the public headers speak only Particles and std types, so
# libraries that write output do not inherit VTK's include paths or link line.
shizuku_library(Io
  DEPENDS Shizuku::core
  PRIVATE_DEPENDS VTK::CommonCore VTK::CommonDataModel VTK::IOXML fmt::fmt EXPAT::EXPAT)
