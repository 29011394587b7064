# Out-of-tree plugins against the installed framework (label "plugin"), and the multi-material
# tutorial (label "case"). The plugin tests share one scratch install (fixture shizukuInstalled).
add_executable(checkOutput checkOutput.cpp)
target_link_libraries(checkOutput PRIVATE Shizuku::io)

set(PLUGIN_WORK ${CMAKE_BINARY_DIR}/plugin-test)
set(PLUGIN_PREFIX ${PLUGIN_WORK}/prefix)

add_test(NAME plugin_install
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_prefix.sh ${CMAKE_COMMAND} ${CMAKE_BINARY_DIR} ${PLUGIN_PREFIX})
shizuku_test_properties(plugin_install PROPERTIES LABELS plugin FIXTURES_SETUP shizukuInstalled TIMEOUT 120)

add_test(NAME plugin_murnaghan
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/plugin_murnaghan.sh ${CMAKE_COMMAND} ${PROJECT_SOURCE_DIR}
          ${PLUGIN_PREFIX} ${PLUGIN_WORK}/murnaghan $<TARGET_FILE:checkOutput>)
shizuku_test_properties(plugin_murnaghan PROPERTIES LABELS plugin FIXTURES_REQUIRED shizukuInstalled TIMEOUT 180)

add_test(NAME plugin_missing_library
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/plugin_missing.sh ${PROJECT_SOURCE_DIR} ${PLUGIN_PREFIX}
          ${PLUGIN_WORK}/missing)
shizuku_test_properties(plugin_missing_library PROPERTIES LABELS plugin FIXTURES_REQUIRED shizukuInstalled TIMEOUT 60)

add_test(NAME case_two_fluids
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/two_fluids.sh ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR}
          ${CMAKE_BINARY_DIR}/case-runs $<TARGET_FILE:checkOutput>)
shizuku_test_properties(case_two_fluids PROPERTIES LABELS case TIMEOUT 120)

# The plugin tutorial's ./Allrun -quick from a renamed copy elsewhere (tests/cases/check_tutorial_quick.sh),
# against the scratch install: it builds its plugin with CMake against that prefix.
add_test(NAME tutorial_quick_customEOS
  COMMAND bash ${PROJECT_SOURCE_DIR}/tests/cases/check_tutorial_quick.sh ${PLUGIN_PREFIX}/bin
          ${PROJECT_SOURCE_DIR}/tutorials/plugins/customEOS ${CMAKE_BINARY_DIR}/tutorial-runs/quick/customEOS
          build/libmurnaghanEOS.so quick/VTK/quick.pvd)
shizuku_test_properties(tutorial_quick_customEOS PROPERTIES LABELS "tutorial;plugin" FIXTURES_REQUIRED shizukuInstalled
  TIMEOUT 180 PASS_REGULAR_EXPRESSION "tutorial quick ok")
