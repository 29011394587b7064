# `-version` of every application: shizuku::versionString() (applications/common/Version.hpp)
# from a source regenerated at every build, so the git revision is the one built even without a
# reconfigure. Only that one small file recompiles when the revision changes.
set(shizuku_revision_cpp ${CMAKE_BINARY_DIR}/generated/ShizukuRevision.cpp)
set(shizuku_revision_command ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DVERSION=${PROJECT_VERSION}
    -DOUT=${shizuku_revision_cpp} -P ${PROJECT_SOURCE_DIR}/cmake/WriteRevision.cmake)
execute_process(COMMAND ${shizuku_revision_command})
add_custom_target(shizukuRevision COMMAND ${shizuku_revision_command} BYPRODUCTS ${shizuku_revision_cpp}
                  COMMENT "Git revision for -version")
add_library(shizukuVersion STATIC ${shizuku_revision_cpp})
target_include_directories(shizukuVersion PUBLIC ${PROJECT_SOURCE_DIR}/applications/common)
add_dependencies(shizukuVersion shizukuRevision)
