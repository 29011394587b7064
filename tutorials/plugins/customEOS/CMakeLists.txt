# An equation of state outside the framework: built against an installed Shizuku and loaded at
# run time by `libs: [...]` in a case's system/controlDict.
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<Shizuku install prefix> && cmake --build build
cmake_minimum_required(VERSION 3.24)
project(murnaghanEOS CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(Shizuku REQUIRED)

# MODULE: a library that is only ever dlopen()ed, never linked against.
add_library(murnaghanEOS MODULE Murnaghan.cpp)
target_link_libraries(murnaghanEOS PRIVATE Shizuku::eos)
