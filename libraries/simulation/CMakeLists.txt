shizuku_library(Simulation
  SOURCES Case.cpp Diagnostics.cpp Watchdog.cpp Simulation.cpp Checkpoint.cpp BuiltinModels.cpp InitialParticleChecks.cpp
  DEPENDS Shizuku::core Shizuku::kernels Shizuku::eos Shizuku::neighbours Shizuku::formulations
          Shizuku::physics Shizuku::integrators Shizuku::io)
