shizuku_library(Formulations
  SOURCES Formulation.cpp common/EosEvaluation.cpp standardSPH/StandardSPH.cpp
          common/KernelSum.cpp common/MassDensity.cpp common/ParticleError.cpp common/PrescribedDensity.cpp common/PressureForce.cpp
          disph/DISPH.cpp ydisph/YDISPH.cpp ydisph/PressureCorrection.cpp volume/VolumeSPH.cpp
  DEPENDS Shizuku::core Shizuku::kernels Shizuku::eos Shizuku::neighbours)
# sqrt without errno, so that the pair loops vectorise (see libraries/neighbours/CMakeLists.txt).
target_compile_options(shizukuFormulations PRIVATE -fno-math-errno)
# Sparse matrices and BiCGSTAB for the Newton step of the Y-DISPH reconciliation.
target_link_libraries(shizukuFormulations PRIVATE Eigen3::Eigen)
