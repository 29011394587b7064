shizuku_test(test_core
  SOURCES ErrorTest.cpp DictionaryTest.cpp ParamsTest.cpp RegistryTest.cpp ParticlesTest.cpp
          PluginsTest.cpp TimersTest.cpp LogTest.cpp ExactSumTest.cpp
  LIBS Shizuku::core ${CMAKE_DL_LIBS})
