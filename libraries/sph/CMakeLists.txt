# The layer every pass over particle pairs stands on: the step context, the pair loops and the
# kernel sums. Formulations, effects and integrators build on it; it knows none of them.
shizuku_library(Sph
  DEPENDS Shizuku::core Shizuku::kernels Shizuku::eos Shizuku::neighbours)
# sqrt without errno, so that the pair loops vectorise (see libraries/neighbours/CMakeLists.txt).
target_compile_options(shizukuSph PRIVATE -fno-math-errno)
