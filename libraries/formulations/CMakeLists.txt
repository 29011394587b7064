shizuku_library(Formulations
  DEPENDS Shizuku::sph Shizuku::parallel)
# sqrt without errno, so that the pair loops vectorise (see libraries/neighbours/CMakeLists.txt).
target_compile_options(shizukuFormulations PRIVATE -fno-math-errno)
# Dense solves of the kernel gradient correction (volume/KernelGradientCorrection.cpp).
target_link_libraries(shizukuFormulations PRIVATE Eigen3::Eigen)
