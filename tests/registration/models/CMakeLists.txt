# Model folders built exactly as libraries/eos or libraries/physics are (shizuku_library globs
# every subfolder's sources), but for the test only: neither installed nor exported.
shizuku_library(RegistrationTestModels NOT_INSTALLED DEPENDS Shizuku::physics)
