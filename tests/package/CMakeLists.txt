# The Debian package as a user gets it (check_deb.sh): built with CPack, its dependencies resolved
# by `apt-get install --simulate`, its files unpacked with `dpkg -x` into a scratch root, Sod run
# and the plugin tutorial built from there. No real `apt install`: the suite runs tests in
# parallel on the machine it tests, and installing into /usr would change what the other tests
# see (an installed libshizuku*.so, sphSolve on PATH) and need root; the scratch root plus the
# simulated install checks the same two things (the files work, the dependencies exist).
add_test(NAME package_deb_smoke
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_deb.sh ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/scratch)
shizuku_test_properties(package_deb_smoke PROPERTIES LABELS "package;plugin" TIMEOUT 600
  PASS_REGULAR_EXPRESSION "package ok")

# -version of every application: the project version and the git revision it was built from.
foreach(app sphSolve sphInit sphSample sphStudy sphEdit)
  add_test(NAME version_${app} COMMAND $<TARGET_FILE:${app}> -version)
  set_tests_properties(version_${app} PROPERTIES LABELS "case"
    PASS_REGULAR_EXPRESSION "^Shizuku ${PROJECT_VERSION} \\(git revision ([0-9a-f]+(-dirty)?|unknown)\\)")
endforeach()
