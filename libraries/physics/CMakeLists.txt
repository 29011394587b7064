shizuku_library(Physics
  SOURCES Effect.cpp artificialViscosity/ArtificialViscosity.cpp artificialViscosity/ViscositySwitch.cpp uniformGravity/UniformGravity.cpp
          walls/Walls.cpp densityDiffusion/DensityDiffusion.cpp laminarViscosity/LaminarViscosity.cpp
          heating/Heating.cpp cooling/Cooling.cpp
  DEPENDS Shizuku::formulations)
# sqrt without errno, so that the vectorised pair loops (densityDiffusion) vectorise (see
# libraries/neighbours/CMakeLists.txt).
target_compile_options(shizukuPhysics PRIVATE -fno-math-errno)
