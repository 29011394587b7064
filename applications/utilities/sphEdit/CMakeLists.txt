add_executable(sphEdit sphEdit.cpp ../../common/CaseEdit.cpp)
target_link_libraries(sphEdit PRIVATE Shizuku::core Shizuku::io CLI11::CLI11 yaml-cpp)
install(TARGETS sphEdit RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
