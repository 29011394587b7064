shizuku_library(Simulation
  SOURCES Case.cpp Diagnostics.cpp Watchdog.cpp Simulation.cpp Checkpoint.cpp BuiltinModels.cpp StopRequest.cpp
          InitialParticleChecks.cpp functions/RunFunction.cpp functions/Probes.cpp functions/PointInterpolation.cpp
  DEPENDS Shizuku::core Shizuku::kernels Shizuku::eos Shizuku::neighbours Shizuku::formulations
          Shizuku::physics Shizuku::integrators Shizuku::io)
