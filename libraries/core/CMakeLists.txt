shizuku_library(Core
  SOURCES Error.cpp Dictionary.cpp Params.cpp Registry.cpp Plugins.cpp Particles.cpp Timers.cpp Log.cpp Threads.cpp
  DEPENDS yaml-cpp fmt::fmt spdlog::spdlog OpenMP::OpenMP_CXX ${CMAKE_DL_LIBS})
