# Exact reference solutions and error norms: pure numerics, used by sphSample and the tests.
shizuku_library(Exact
  DEPENDS Shizuku::core)
