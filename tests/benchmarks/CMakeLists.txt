# Benchmarks: built with the project, never run as tests (timings are not assertions).
find_package(benchmark REQUIRED)
add_executable(shizukuBenchmarks KernelBenchmarks.cpp GravityBenchmarks.cpp NeighbourBenchmarks.cpp)
target_link_libraries(shizukuBenchmarks PRIVATE Shizuku::simulation Shizuku::init benchmark::benchmark)
add_executable(runBoxBenchmark runBoxBenchmark.cpp)
target_link_libraries(runBoxBenchmark PRIVATE Shizuku::simulation Shizuku::init CLI11::CLI11)
