# A model is its folder and nothing else: models/ holds one EOS and one effect, each in its own
# folder that no other file names. shizuku_library (cmake/ShizukuLibrary.cmake, the function every
# model library is built with) compiles them into a library, and sphSolve's own source linked
# with it (sphSolveFolderModels) must list both and run a case that uses them; nothing calls into
# the library, so this also checks that the link keeps it (--no-as-needed).
add_subdirectory(models)
get_target_property(solver_libs sphSolve LINK_LIBRARIES)
add_executable(sphSolveFolderModels ${PROJECT_SOURCE_DIR}/applications/solvers/sphSolve/sphSolve.cpp)
target_link_libraries(sphSolveFolderModels PRIVATE ${solver_libs} Shizuku::registrationtestmodels)

add_test(NAME registration_model_folders
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_model_folders.sh $<TARGET_FILE:sphSolveFolderModels>
          $<TARGET_FILE:sphInit> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/run)
set_tests_properties(registration_model_folders PROPERTIES LABELS case TIMEOUT 120)
