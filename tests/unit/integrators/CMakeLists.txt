shizuku_test(test_integrators SOURCES AdvanceTest.cpp LIBS Shizuku::integrators)
