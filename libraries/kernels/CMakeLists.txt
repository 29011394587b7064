shizuku_library(Kernels DEPENDS Shizuku::core)
