shizuku_library(Neighbours
  DEPENDS Shizuku::core Shizuku::kernels)
# sqrt without errno: otherwise every std::sqrt is a possible library call that writes memory,
# and no pair loop vectorises (results are unchanged: sqrt is correctly rounded either way).
target_compile_options(shizukuNeighbours PRIVATE -fno-math-errno)
