shizuku_library(Eos
  DEPENDS Shizuku::core)
