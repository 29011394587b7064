shizuku_test(test_eos
  SOURCES RootFinderTest.cpp EosSweepTest.cpp EosInverseTest.cpp EosInputErrorsTest.cpp TillotsonTest.cpp
          DefaultInverseTest.cpp MaterialsTest.cpp FreeSurfaceCapabilitiesTest.cpp
  LIBS Shizuku::eos)
