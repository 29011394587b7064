shizuku_library(Integrators
  DEPENDS Shizuku::formulations)
