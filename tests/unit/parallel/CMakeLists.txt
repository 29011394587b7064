shizuku_test(test_parallel
  SOURCES HilbertCurveTest.cpp DecompositionTest.cpp SerialOrderTest.cpp RemoteGhostsTest.cpp HaloChangesTest.cpp
    DistributedSortTest.cpp
  LIBS Shizuku::parallel)
