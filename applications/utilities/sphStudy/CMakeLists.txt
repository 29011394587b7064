add_executable(sphStudy sphStudy.cpp ../../common/CaseEdit.cpp StudyPaths.cpp PointProcess.cpp)
target_link_libraries(sphStudy PRIVATE Shizuku::core Shizuku::io CLI11::CLI11 yaml-cpp)
install(TARGETS sphStudy RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
