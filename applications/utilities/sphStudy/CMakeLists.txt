# The studyDict reader is a library of its own: the fuzzer (tests/fuzz) links it too.
add_library(sphStudyDict STATIC StudyDict.cpp StudyPaths.cpp)
target_include_directories(sphStudyDict PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sphStudyDict PUBLIC Shizuku::core Shizuku::io)
add_executable(sphStudy sphStudy.cpp ../../common/CaseEdit.cpp PointProcess.cpp)
target_link_libraries(sphStudy PRIVATE sphStudyDict Shizuku::core Shizuku::io CLI11::CLI11 yaml-cpp)
install(TARGETS sphStudy RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
