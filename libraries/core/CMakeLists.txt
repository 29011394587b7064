shizuku_library(Core
  DEPENDS yaml-cpp fmt::fmt spdlog::spdlog OpenMP::OpenMP_CXX ${CMAKE_DL_LIBS})
