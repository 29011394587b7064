shizuku_test(test_parallel
  SOURCES HilbertCurveTest.cpp DecompositionTest.cpp SerialOrderTest.cpp RemoteGhostsTest.cpp HaloChangesTest.cpp
    DistributedSortTest.cpp BiCGSTABTest.cpp
  LIBS Shizuku::parallel Eigen3::Eigen)
# Eigen's own BiCGSTAB (the reference of BiCGSTABTest) trips GCC 12's -Wmaybe-uninitialized in
# its AVX-512 packet code: a false positive inside Eigen.
target_compile_options(test_parallel PRIVATE -Wno-maybe-uninitialized)
