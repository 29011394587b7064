shizuku_library(Init
  DEPENDS Shizuku::core Shizuku::eos
  PRIVATE_DEPENDS PkgConfig::MUPARSER)
