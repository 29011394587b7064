# ParaView is the post-processor users work in, so this test checks the output the way ParaView
# reads it: the .pvd series, its physical times and the point arrays at the last step.
add_executable(write_sample_series write_sample_series.cpp)
target_link_libraries(write_sample_series PRIVATE Shizuku::io)

# Debian puts pvpython in python3-paraview, which cannot be installed beside libvtk9-dev (it
# replaces python3-vtk9); unpacking that package elsewhere and pointing SHIZUKU_PVPYTHON at its
# usr/bin/pvpython works (see check_pvd.py).
find_program(SHIZUKU_PVPYTHON NAMES pvpython DOC "ParaView's Python interpreter, for the paraview-labelled tests")

set(series_dir ${CMAKE_CURRENT_BINARY_DIR}/sample_series)
set(expected_times "0,0.30000000000000004,1.3333333333333333")
set(expected_arrays "Velocity,Density,Pressure,InternalEnergy,Mass,SmoothingLength,Id,Material")

if(SHIZUKU_PVPYTHON)
  # Offscreen: the check renders nothing, but ParaView's Qt/OpenGL start-up must not ask for a display.
  add_test(NAME paraview_sample_series
    COMMAND ${CMAKE_COMMAND} -E env QT_QPA_PLATFORM=offscreen
            ${CMAKE_COMMAND}
              -DWRITER=$<TARGET_FILE:write_sample_series> -DPVPYTHON=${SHIZUKU_PVPYTHON}
              -DSCRIPT=${CMAKE_CURRENT_SOURCE_DIR}/check_pvd.py -DDIR=${series_dir}
              -DTIMES=${expected_times} -DARRAYS=${expected_arrays}
              -P ${CMAKE_CURRENT_SOURCE_DIR}/RunSeriesCheck.cmake)
  shizuku_test_properties(paraview_sample_series PROPERTIES LABELS "paraview" TIMEOUT 300)
else()
  add_test(NAME paraview_sample_series
    COMMAND sh -c "echo 'SKIPPED: pvpython not found (Debian: it is in python3-paraview, not paraview; configure with -DSHIZUKU_PVPYTHON=<path to pvpython>)'; exit 77")
  set_tests_properties(paraview_sample_series PROPERTIES LABELS "paraview" SKIP_RETURN_CODE 77)
endif()

# The Sod tutorial's own output, as a user opens it after Allrun (fixture from tests/cases).
if(SHIZUKU_PVPYTHON)
  add_test(NAME paraview_sod_tutorial
    COMMAND ${CMAKE_COMMAND} -E env QT_QPA_PLATFORM=offscreen
            ${SHIZUKU_PVPYTHON} --force-offscreen-rendering ${CMAKE_CURRENT_SOURCE_DIR}/check_pvd.py
            ${CMAKE_BINARY_DIR}/tutorial-runs/sod/VTK/sod.pvd "0,0.05,0.1,0.15,0.2"
            "Velocity,Density,Pressure,InternalEnergy,Mass,SmoothingLength,Id,Material,BalsaraSwitch")
  shizuku_test_properties(paraview_sod_tutorial PROPERTIES LABELS "paraview" TIMEOUT 300 FIXTURES_REQUIRED sodOutput)
else()
  add_test(NAME paraview_sod_tutorial
    COMMAND sh -c "echo 'SKIPPED: pvpython not found (run etc/install-pvpython.sh)'; exit 77")
  set_tests_properties(paraview_sod_tutorial PROPERTIES LABELS "paraview" SKIP_RETURN_CODE 77)
endif()

# shizukuRender as the tutorials call it, headless (xvfb-run), on the Sod tutorial's output and
# on a short still-tank run with walls; the pictures must not be blank (check_render.sh).
if(SHIZUKU_PVPYTHON)
  add_test(NAME paraview_render_not_blank
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_render.sh ${CMAKE_BINARY_DIR}/bin/shizukuRender
            ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/tutorial-runs/sod
            ${CMAKE_CURRENT_BINARY_DIR}/render)
  shizuku_test_properties(paraview_render_not_blank PROPERTIES LABELS "paraview" TIMEOUT 300
    FIXTURES_REQUIRED sodOutput PASS_REGULAR_EXPRESSION "render ok")
else()
  add_test(NAME paraview_render_not_blank
    COMMAND sh -c "echo 'SKIPPED: pvpython not found (run etc/install-pvpython.sh)'; exit 77")
  set_tests_properties(paraview_render_not_blank PROPERTIES LABELS "paraview" SKIP_RETURN_CODE 77)
endif()
