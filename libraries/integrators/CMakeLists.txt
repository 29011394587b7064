shizuku_library(Integrators
  DEPENDS Shizuku::sph)
