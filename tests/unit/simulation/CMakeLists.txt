shizuku_test(test_simulation SOURCES EtaEstimateTest.cpp LIBS Shizuku::simulation)
