# Distributed runs (libraries/parallel) against the serial run, on 1, 2 and 3 processes
# (mpirun --oversubscribe: more processes than the machine's cores is fine for these small cases).
# Label mpi. Without MPI (SHIZUKU_MPI OFF) one test says so and is reported as skipped.
if(NOT SHIZUKU_MPI)
  add_test(NAME mpi_not_built COMMAND ${CMAKE_COMMAND} -E echo "built without MPI (SHIZUKU_MPI OFF): the mpi tests are skipped")
  set_tests_properties(mpi_not_built PROPERTIES LABELS mpi SKIP_REGULAR_EXPRESSION "skipped")
  return()
endif()

# mpi_matches_serial(<name> <case dir> <endTime> <writeInterval> <steps of the first half>
#                    [<edit of the case: "<dictionary>:<key>: <value>"> | functions=<file> | report ...])
# (check_mpi_matches_serial.sh says what functions= and report check).
function(mpi_matches_serial NAME CASE END INTERVAL HALF)
  add_test(NAME mpi_${NAME}_matches_serial
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_mpi_matches_serial.sh ${CMAKE_BINARY_DIR}/bin ${MPIEXEC_EXECUTABLE}
            ${CASE} ${CMAKE_BINARY_DIR}/mpi-runs/${NAME} ${END} ${INTERVAL} ${HALF} ${ARGN})
  shizuku_test_properties(mpi_${NAME}_matches_serial PROPERTIES LABELS mpi TIMEOUT 180
    PASS_REGULAR_EXPRESSION "mpi ok")
endfunction()
# Sod in 1D (periodic tube, 2025 particles, viscosity with the Balsara switch), the 2D Sedov
# blast of tests/hard (periodic in both directions: corner images; 2304 particles) and the 2D
# dam break tutorial at dx = a/20 (walls, gravity, delta-SPH, volume SPH; 1712 particles).
mpi_matches_serial(sod1D ${PROJECT_SOURCE_DIR}/tutorials/shockTube/sod 0.012 0.004 50)
mpi_matches_serial(sedov2D ${PROJECT_SOURCE_DIR}/tests/hard/cases/sedov2D 0.012 0.004 20)
mpi_matches_serial(damBreak2D ${PROJECT_SOURCE_DIR}/tutorials/freeSurface/damBreak 0.02 0.005 40)
# Individual time steps (libraries/integrators/BlockTimeSteps.hpp): the Sedov blast in bins 0-5
# with the limiter's wakes crossing the processes, stopped in the middle of a cycle (step 20 of
# 53) on 2 processes and continued on 3; the Sod tube likewise, with volume SPH and the
# time-dependent viscosity (the other models individual time steps take).
mpi_matches_serial(sedov2D_individualTimeSteps ${PROJECT_SOURCE_DIR}/tests/hard/cases/sedov2D 0.012 0.004 20
  "sphSchemes:integrator: {type: leapfrog, cfl: 0.3, individualTimeSteps: {maxLevels: 6}}")
mpi_matches_serial(sod1D_individualTimeSteps ${PROJECT_SOURCE_DIR}/tutorials/shockTube/sod 0.008 0.004 50
  "sphSchemes:integrator: {type: leapfrog, cfl: 0.3, individualTimeSteps: {maxLevels: 6}}"
  "sphSchemes:formulation: {type: volume}"
  "physics:viscosity: {type: artificialViscosity, alpha: 1.0, balsara: true, alphaMin: 0.1}")
# A sub-step sends only what its active particles changed: the processes that hold a remote
# ghost drift it as its owner does (Evaluator::drift), the halo's changes cost a bit per ghost,
# and the per-slot arrays send only the entries that matter. The same Sedov run as above, bit for
# bit; the bounds are below what the earlier exchange sent (497 and 1413 bytes per
# particle-update on 2 and 3 processes, every ghost's x, v, u at every sub-step), above the
# current figures (382 and 1062; libraries/parallel/README.md, "Measured").
add_test(NAME mpi_individualTimeSteps_sends_active_particles_only
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_mpi_matches_serial.sh ${CMAKE_BINARY_DIR}/bin ${MPIEXEC_EXECUTABLE}
          ${PROJECT_SOURCE_DIR}/tests/hard/cases/sedov2D ${CMAKE_BINARY_DIR}/mpi-runs/sendsActiveOnly 0.012 0.004 20
          "sphSchemes:integrator: {type: leapfrog, cfl: 0.3, individualTimeSteps: {maxLevels: 6}}" bytes=440:1240)
shizuku_test_properties(mpi_individualTimeSteps_sends_active_particles_only PROPERTIES LABELS mpi TIMEOUT 180
  PASS_REGULAR_EXPRESSION "mpi ok")
# Y-DISPH with a stiff Tait liquid in a periodic 2D box (625 particles): the EOS reconciliation's
# Newton steps and linear solves after every step, its statistics in the report.
mpi_matches_serial(ydisph ${CMAKE_CURRENT_SOURCE_DIR}/cases/ydisphTaitBox 0.02 0.01 8 report)
# The dam break with probes (a scalar, a vector, wall points) and depth gauges: their files.
mpi_matches_serial(probes ${PROJECT_SOURCE_DIR}/tutorials/freeSurface/damBreak 0.02 0.005 40
  functions=${CMAKE_CURRENT_SOURCE_DIR}/damBreakProbes.yaml)
# Heating and cooling on the Sod tube (1000 particles): the energy ledgers in the report's total.
mpi_matches_serial(heatingCooling ${CMAKE_CURRENT_SOURCE_DIR}/cases/coolingTube 0.02 0.01 20 report)

# Every model runs under mpirun: the ones once refused are accepted (the tests above and
# check_mpi_selfGravity.sh check their results).
add_test(NAME mpi_accepts_every_model
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_mpi_accepts_every_model.sh ${CMAKE_BINARY_DIR}/bin ${MPIEXEC_EXECUTABLE}
          ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/mpi-runs/accepts)
shizuku_test_properties(mpi_accepts_every_model PROPERTIES LABELS mpi TIMEOUT 120
  PASS_REGULAR_EXPRESSION "every model accepted")

# mpi_program_tests(<test name> <target> <timeout> <pass text>): <target> under mpirun on 1, 2 and
# 3 processes, tests <test name>_np1/2/3, passing when the root prints <pass text>.
function(mpi_program_tests NAME TARGET TIMEOUT PASS)
  foreach(np 1 2 3)
    add_test(NAME ${NAME}_np${np}
      COMMAND ${MPIEXEC_EXECUTABLE} --oversubscribe --allow-run-as-root --mca mpi_yield_when_idle 1 -np ${np}
              $<TARGET_FILE:${TARGET}>)
    shizuku_test_properties(${NAME}_np${np} PROPERTIES LABELS mpi TIMEOUT ${TIMEOUT}
      ENVIRONMENT OMP_NUM_THREADS=1 PASS_REGULAR_EXPRESSION "${PASS}")
  endforeach()
endfunction()

# selfGravity across processes: the tree's forces against the direct sum and, fully opened,
# against the serial run's (SelfGravityForcesMpi.cpp), on 1, 2 and 3 processes.
add_executable(mpiSelfGravityForces SelfGravityForcesMpi.cpp)
target_link_libraries(mpiSelfGravityForces PRIVATE Shizuku::physics)
target_include_directories(mpiSelfGravityForces PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/selfGravity)
mpi_program_tests(mpi_selfGravity_forces mpiSelfGravityForces 120 "selfGravity forces ok")

# The sample sort that orders a distributed run's particles (the serial index, the curve's cuts)
# against std::stable_sort and one process's cuts (DistributedSortMpi.cpp), on 1, 2 and 3 processes.
add_executable(mpiDistributedSort DistributedSortMpi.cpp)
target_link_libraries(mpiDistributedSort PRIVATE Shizuku::parallel)
mpi_program_tests(mpi_distributedSort mpiDistributedSort 60 "distributed sort ok")

# Order-free reductions (ExactSumMpi.cpp): Collective's exact sum and the distributed BiCGSTAB give
# the one-process bits on 1, 2 and 3 processes.
add_executable(mpiExactSum ExactSumMpi.cpp)
target_link_libraries(mpiExactSum PRIVATE Shizuku::parallel)
mpi_program_tests(mpi_exactSum_and_bicgstab_match_serial mpiExactSum 60 "exact reductions ok")

# The hard suite's small self-gravitating polytrope on 2 and 3 processes against the serial run
# (check_mpi_selfGravity.sh: energy conservation, the final state, at θ = 0.5 and fully opened).
add_test(NAME mpi_selfGravity_polytrope_matches_serial
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_mpi_selfGravity.sh ${CMAKE_BINARY_DIR}/bin ${MPIEXEC_EXECUTABLE}
          ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/mpi-runs/selfGravityPolytrope 0.3)
shizuku_test_properties(mpi_selfGravity_polytrope_matches_serial PROPERTIES LABELS mpi TIMEOUT 300
  PASS_REGULAR_EXPRESSION "selfGravity polytrope ok")

# The start-up read (libraries/parallel/ScatterShares.hpp, RootOnly.hpp): the root's particles
# scattered in shares, in pieces down to 5 bytes, and the root's errors on every process
# (StartupScatterMpi.cpp), on 1, 2 and 3 processes.
add_executable(mpiStartupScatter StartupScatterMpi.cpp)
target_link_libraries(mpiStartupScatter PRIVATE Shizuku::parallel)
mpi_program_tests(mpi_startup_scatter mpiStartupScatter 60 "startup scatter ok")

# The same through sphSolve (check_mpi_startup.sh): every process holds its share right after
# start-up, from the initial particles (3 processes) and from the checkpoint (2); a missing or
# truncated initial file and a corrupted checkpoint end every process of mpirun -np 2 with the
# serial run's message and exit code, without a hang.
foreach(mode shares brokenFiles)
  add_test(NAME mpi_startup_${mode}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_mpi_startup.sh ${CMAKE_BINARY_DIR}/bin ${MPIEXEC_EXECUTABLE}
            ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/mpi-runs/startup_${mode} ${mode})
  shizuku_test_properties(mpi_startup_${mode} PROPERTIES LABELS mpi TIMEOUT 300
    PASS_REGULAR_EXPRESSION "startup ${mode} ok")
endforeach()

# Communicator::exchange, with the receive counts known and by the nonblocking consensus, on
# sparse random patterns (empty exchanges, silent processes, bytes to oneself, messages over
# 1 MiB), every byte checked (SparseExchangeMpi.cpp), on 1, 2 and 3 processes.
add_executable(mpiSparseExchange SparseExchangeMpi.cpp)
target_link_libraries(mpiSparseExchange PRIVATE Shizuku::parallel)
mpi_program_tests(mpi_sparseExchange mpiSparseExchange 60 "sparse exchange ok")
