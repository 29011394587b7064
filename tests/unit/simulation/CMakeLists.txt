shizuku_test(test_simulation SOURCES EtaEstimateTest.cpp PointInterpolationTest.cpp WatchdogEnergyTest.cpp LIBS Shizuku::simulation)
