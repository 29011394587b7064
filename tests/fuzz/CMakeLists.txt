# libFuzzer targets (SHIZUKU_FUZZ=ON, clang only): caseFuzzer (bytes -> dictionaries -> validated
# case), vtpFuzzer (bytes -> .vtp -> particles), studyDictFuzzer (bytes -> sphStudy's studyDict).
# etc/runFuzzer.sh configures its own build directory with clang and the sanitizer flags on every
# library (so they are instrumented too) and runs them.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SHIZUKU_FUZZ=ON needs clang++ (libFuzzer); configure with -DCMAKE_CXX_COMPILER=clang++")
endif()
add_executable(caseFuzzer CaseFuzzer.cpp)
target_link_libraries(caseFuzzer PRIVATE Shizuku::simulation Shizuku::io)
add_executable(vtpFuzzer VtpFuzzer.cpp)
target_link_libraries(vtpFuzzer PRIVATE Shizuku::io)
add_executable(studyDictFuzzer StudyDictFuzzer.cpp)
target_link_libraries(studyDictFuzzer PRIVATE sphStudyDict)
foreach(target caseFuzzer vtpFuzzer studyDictFuzzer)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
