# Unit tests (GoogleTest) per library, plus the fast verification cases through the CLI.
# The tests are glue around the libraries' code, which keeps its own optimisation: -O1 builds
# them in about 30 % less time than -O2 (GoogleTest's and the fixtures' templates; the sanitized
# build's largest units) and they run at the libraries' speed.
add_compile_options(-O1)
add_executable(uwblast_tests test_config.cpp test_output.cpp test_validation.cpp test_blast_parts.cpp
                             test_checkpoint.cpp test_parallel_for.cpp test_survive.cpp
                             test_field_inputs.cpp)
target_link_libraries(uwblast_tests PRIVATE uwblast_scenario GTest::gtest_main)
target_compile_definitions(uwblast_tests PRIVATE UWBLAST_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(uwblast_tests DISCOVERY_TIMEOUT 60)
# Unity builds (scripts/build.sh, UWBLAST_UNITY=1): its file-local helpers share names.
set_source_files_properties(test_survive.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
# The charge's burn against its ODEs: 20 000 fluid steps each, 44 s sanitized (3 s in Release), so
# the Release run only; the sanitized blast tests run the same burn (not its heat loss, off by
# default).
add_executable(uwblast_charge_burn_tests test_charge_burn.cpp)
target_link_libraries(uwblast_charge_burn_tests PRIVATE uwblast_scenario GTest::gtest_main)
gtest_discover_tests(uwblast_charge_burn_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS slow)

set(UWB $<TARGET_FILE:uwblast>)
add_test(NAME cli.check_bad_case COMMAND ${CMAKE_COMMAND} -DUWB=${UWB}
         -DCASE=${CMAKE_CURRENT_SOURCE_DIR}/data/bad_case.toml
         -P ${CMAKE_CURRENT_SOURCE_DIR}/check_bad_case.cmake)
add_test(NAME cli.validate_json COMMAND ${CMAKE_COMMAND} -DUWB=${UWB} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/validate.json
         -P ${CMAKE_CURRENT_SOURCE_DIR}/validate_json.cmake)
add_test(NAME cli.run_bubble COMMAND ${CMAKE_COMMAND} -DUWB=${UWB} -DCASE=${PROJECT_SOURCE_DIR}/cases/bubble.toml
         -DOUT=${CMAKE_CURRENT_BINARY_DIR}/run_bubble -P ${CMAKE_CURRENT_SOURCE_DIR}/run_case.cmake)
add_test(NAME docs.case_reference_in_sync COMMAND ${CMAKE_COMMAND} -DUWB=${UWB}
         -DDOC=${PROJECT_SOURCE_DIR}/docs/case-reference.md -P ${CMAKE_CURRENT_SOURCE_DIR}/doc_in_sync.cmake)
# `uwblast validate --only PREFIX [ARGS]` as the CTest validate.PREFIX, on one OpenMP thread as
# the CLI runs' --threads 1 (`validate` has no such option; OpenMP would take every core): ctest
# -j2 runs another test beside it, and two threads spinning at each barrier for a core the other
# test holds made validate.dem.stack_at_rest take 190 s instead of 65 s. Every case writes
# byte-identical JSON on 1 and 2 threads (the DEM and the cell loops are deterministic for any
# thread count; the Dem*.BitIdentical* and parallel_for tests set their thread counts themselves).
function(add_validate_test prefix)
  add_test(NAME validate.${prefix} COMMAND ${UWB} validate ${ARGN} --only ${prefix})
  set_tests_properties(validate.${prefix} PROPERTIES ENVIRONMENT OMP_NUM_THREADS=1)
endfunction()
# The fast verification cases, one CTest per library prefix.
foreach(prefix coupling dem fluid.rayleigh_plesset fluid.hydrostatic fluid.obstacle_hydrostatic
               fluid.mass_conservation fluid.tank_bubble fluid.velocity_inlet fluid.cavitation)
  add_validate_test(${prefix} --fast)
endforeach()
# The DEM cases take 27 s in Release and 215 s sanitized, the longest ASan test: they stay in the
# Release run; the DEM's unit tests (tests/dem) and the blast and restart runs exercise the same
# contact and integration code under the sanitizers.
set_tests_properties(validate.dem PROPERTIES LABELS slow)
# The same for the inlet case (19 s in Release, 97 s sanitized): the inlet's faces and fluxes run
# sanitized in the fluid's unit tests.
set_tests_properties(validate.fluid.velocity_inlet PROPERTIES LABELS slow)
# And the tank bubble (12 s in Release, 64 s sanitized): the fluid's unit and MPI tests run the
# same solver sanitized.
set_tests_properties(validate.fluid.tank_bubble PROPERTIES LABELS slow)
# And the tank at rest, with and without the bench's blocked cells (4 s in Release, 17 and 18 s
# sanitized): fluid.pressure_np1/np2 run the same Solver sanitized on a tank with walls, the
# pressure outlet, a free surface and an obstacle's blocked cells (FluidSolverRanks, the whole
# grid and the split one), as do the FluidSolver unit tests.
set_tests_properties(validate.fluid.hydrostatic validate.fluid.obstacle_hydrostatic
                     PROPERTIES LABELS slow)
# Known failure, kept visible: the Martin & Moyce surge front at T = 0.62 is 13 % ahead (limit
# 10 %) on every grid (issue 5). scripts/test.sh leaves the label out; `uwblast validate` shows it.
add_validate_test(fluid.dam_break --fast)
set_tests_properties(validate.fluid.dam_break PROPERTIES LABELS known_failure)
find_program(CHROMIUM NAMES chromium chromium-browser REQUIRED)
add_test(NAME report.opens_in_browser COMMAND ${CMAKE_COMMAND} -DUWB=${UWB} -DCHROMIUM=${CHROMIUM}
         -DCASE=${PROJECT_SOURCE_DIR}/cases/bubble.toml -DOUT=${CMAKE_CURRENT_BINARY_DIR}/report_bubble
         "-DGROUPS=bubble;cost" -P ${CMAKE_CURRENT_SOURCE_DIR}/report_in_browser.cmake)
# The blast's report as an engineer's: pile, velocities, bubble, charge, cost; profile first.
add_test(NAME report.blast_in_browser COMMAND ${CMAKE_COMMAND} -DUWB=${UWB} -DCHROMIUM=${CHROMIUM}
         -DCASE=${CMAKE_CURRENT_SOURCE_DIR}/data/blast_small.toml -DOUT=${CMAKE_CURRENT_BINARY_DIR}/report_blast
         -DFROM=${CMAKE_CURRENT_BINARY_DIR}/blast_small
         "-DGROUPS=pile;velocities;bubble;charge;cost" "-DLEAD=pile_profile;velocities" -DNESTED=1
         "-DREASON=no front block reached 100 mm"
         -P ${CMAKE_CURRENT_SOURCE_DIR}/report_in_browser.cmake)
# A GoogleTest executable (with tests/parallel/mpi_main.cpp) run on 1, 2, 3 and 4 MPI ranks as
# NAME_np1 ... NAME_np4: 3 divides no grid of the tests, and oversubscribing the cores is fine.
# 3 and 4 ranks in the Release run only (labelled slow): sanitized and oversubscribing the 2 cores
# they took 6-43 s each against 1-5 s in Release, and 1 and 2 ranks run the same code sanitized.
function(add_mpi_tests name target)
  foreach(n 1 2 3 4)
    add_test(NAME ${name}_np${n}
             COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${n} --oversubscribe
                     $<TARGET_FILE:${target}>)
    set_tests_properties(${name}_np${n} PROPERTIES LABELS mpi TIMEOUT 300 ENVIRONMENT
      "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMP_NUM_THREADS=1;LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/fluid/lsan.supp:print_suppressions=0;ASAN_OPTIONS=fast_unwind_on_malloc=0")
    if(n GREATER 2)
      set_tests_properties(${name}_np${n} PROPERTIES LABELS "mpi;slow")
    endif()
  endforeach()
endfunction()
# Per-library unit tests live in tests/<lib>/ (each folder has its own CMakeLists.txt).
foreach(lib parallel dem fluid coupling cfddem analysis scenario)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${lib}/CMakeLists.txt)
    add_subdirectory(${lib})
  endif()
endforeach()
add_test(NAME repose.angle_rises_with_friction COMMAND ${CMAKE_COMMAND} -DUWB=${UWB}
         -DCASE=${CMAKE_CURRENT_SOURCE_DIR}/data/repose_small.toml -DOUT=${CMAKE_CURRENT_BINARY_DIR}/repose_small
         -P ${CMAKE_CURRENT_SOURCE_DIR}/repose_trend.cmake)
set_tests_properties(repose.angle_rises_with_friction PROPERTIES LABELS "slow;repose")
add_test(NAME repose.input_and_angle_cli COMMAND ${CMAKE_COMMAND} -DUWB=${UWB}
         -DCASE=${CMAKE_CURRENT_SOURCE_DIR}/data/repose_small.toml -DOUT=${CMAKE_CURRENT_BINARY_DIR}/repose_cli
         -P ${CMAKE_CURRENT_SOURCE_DIR}/repose_cli.cmake)
set_tests_properties(repose.input_and_angle_cli PROPERTIES LABELS repose)
add_test(NAME blast.charge_threshold COMMAND ${CMAKE_COMMAND} -DUWB=${UWB}
         -DCASES=${PROJECT_SOURCE_DIR}/cases -DOUT=${CMAKE_CURRENT_BINARY_DIR}/blast_threshold
         -P ${CMAKE_CURRENT_SOURCE_DIR}/blast_threshold.cmake)
# COST: a fresh build folder has no timings; the longest tests start first (no lone tail).
set_tests_properties(blast.charge_threshold PROPERTIES LABELS "slow;blast" COST 100)
add_test(NAME blast.small_scenario COMMAND ${CMAKE_COMMAND} -DUWB=${UWB}
         -DCASE=${CMAKE_CURRENT_SOURCE_DIR}/data/blast_small.toml -DOUT=${CMAKE_CURRENT_BINARY_DIR}/blast_small
         -P ${CMAKE_CURRENT_SOURCE_DIR}/blast_small.cmake)
# Its run folder (`-q run blast_small.toml --threads 1`) is the run that report.blast_in_browser
# and vtk.blocks_in_paraview check: the same command gives the same files (11 s sanitized each).
set_tests_properties(blast.small_scenario PROPERTIES FIXTURES_SETUP blast_small_run)
set_tests_properties(report.blast_in_browser PROPERTIES FIXTURES_REQUIRED blast_small_run)
# Runs that survive (issue 18): run folders, signals, blow-ups, the bubble's first step, MPI
# ranks and the whole-case checks, through the CLI.
foreach(group folders signal blowup fluid mpi check)
  add_test(NAME cli.survive_${group}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/survive_cli.sh ${UWB} ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/survive_${group} ${group})
endforeach()
# The fluid kind distributed (issue 17): 2 and 3 ranks (3 divides no axis of the grid) against
# one, bit for bit; the .pvtr frames opened in ParaView.
foreach(n 2 3)
  add_test(NAME mpi.fluid_tank_np${n}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fluid_ranks.sh ${UWB} ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/fluid_ranks_np${n} ${n} fluid.pvd
                   ${PROJECT_SOURCE_DIR}/cases/fluid_charge_tank.toml --set fluid.end_time=0.003
                   --set output.vtk_interval=0.001)
  # No PROCESSORS: ctest would wait for every slot to be free and run it alone at the end (the
  # oversubscribed ranks share the cores with whatever else runs); COST starts it early.
  set_tests_properties(mpi.fluid_tank_np${n} PROPERTIES LABELS mpi COST 40)
endforeach()
# The coupled kind: the fluid distributed, the DEM whole on each rank, the coupler on each rank's
# part; a gas charge in a stack of 216 blocks, its first 0.8 ms, bit for bit. (Before the sums
# were exact the ranks' round-off grew tenfold every 0.1 ms in the stack's collisions.)
foreach(n 2 3)
  add_test(NAME mpi.coupled_stack_np${n}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fluid_ranks.sh ${UWB} ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/coupled_ranks_np${n} ${n} vtk/fluid.pvd
                   ${PROJECT_SOURCE_DIR}/cases/coupling_charge_stack.toml --set run.end_time=0.0008
                   --set run.output_interval=0.0002)
  set_tests_properties(mpi.coupled_stack_np${n} PROPERTIES LABELS mpi COST 30)
endforeach()
# 3 ranks in the Release run only (56 s sanitized and oversubscribed; 2 ranks run sanitized): the
# uneven splits' box arithmetic runs sanitized in parallel.decomposition_np3.
set_tests_properties(mpi.coupled_stack_np3 PROPERTIES LABELS "mpi;slow")
# The small blast (settle, charge, shot) the same way, its first millisecond, bit for bit.
foreach(n 2 3)
  add_test(NAME mpi.blast_small_np${n}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fluid_ranks.sh ${UWB} ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/blast_ranks_np${n} ${n} vtk/fluid.pvd
                   ${CMAKE_CURRENT_SOURCE_DIR}/data/blast_small.toml --set run.end_time=0.001)
  set_tests_properties(mpi.blast_small_np${n} PROPERTIES LABELS "mpi;blast" COST 30)
endforeach()
# Both in the Release run only: the coupled stack on 3 ranks runs the same code sanitized.
set_tests_properties(mpi.blast_small_np2 mpi.blast_small_np3 PROPERTIES LABELS "mpi;blast;slow")
# The dem kind with its flat-faced blocks split over the ranks: the throw of the 1331-block stack,
# 8 ms, on 3 ranks (the cuts divide no axis of the stack); the block frames byte-identical to one
# rank's, and blocks crossing between the ranks (42 in 8 ms). (2 ranks: dem.ranks_np2.)
add_test(NAME mpi.dem_throw_np3
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/dem_ranks.sh ${UWB} ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/dem_ranks_np3 3 20
                 ${PROJECT_SOURCE_DIR}/bench/dem_throw_blocks.toml --set dem.end_time=0.008
                 --set dem.output.vtk_interval=0.002)
# Release run only (350 s sanitized, oversubscribed): dem.ranks_np2 runs the same code sanitized.
set_tests_properties(mpi.dem_throw_np3 PROPERTIES LABELS "mpi;slow" COST 30)
# In the Release run only (75 s sanitized): the fluid's MPI unit tests (fluid.pressure_np*: the
# solver on 1-4 ranks against the whole grid, cell by cell; 1 and 2 sanitized) and
# mpi.coupled_stack_np3 run the halo code sanitized.
set_tests_properties(mpi.fluid_tank_np2 mpi.fluid_tank_np3 PROPERTIES LABELS "mpi;slow")
# The field bench (kind = "field", issue 17): the small bench's outputs and its second hole
# firing at 5 ms; on 2 and 3 ranks (the fragments split with the fluid's boxes, the holes' gas in
# another rank's cells) against one, bit for bit, the fluid frames one dataset, to 0.5 ms after
# the second hole.
add_test(NAME field.small COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/field_small.sh ${UWB}
                                  ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/field_small)
foreach(n 2 3)
  add_test(NAME mpi.field_small_np${n}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fluid_ranks.sh ${UWB} ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/field_ranks_np${n} ${n} vtk/fluid.pvd
                   ${CMAKE_CURRENT_SOURCE_DIR}/data/field_small.toml --set run.end_time=0.0055
                   --set run.vtk_interval=0.002)
  set_tests_properties(mpi.field_small_np${n} PROPERTIES LABELS mpi COST 20)
endforeach()
set_tests_properties(mpi.field_small_np3 PROPERTIES LABELS "mpi;slow")
# Black powder on the field bench: a burn for each hole, from when it fires; on 2 ranks its
# burn's sums (each hole's pressure, its gas's volume) are exact, as the bubble's: bit for bit.
add_test(NAME field.black_powder COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/field_black_powder.sh
                                         ${UWB} ${PROJECT_SOURCE_DIR}
                                         ${CMAKE_CURRENT_BINARY_DIR}/field_black_powder)
add_test(NAME mpi.field_black_powder_np2
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fluid_ranks.sh ${UWB} ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/field_bp_ranks_np2 2 vtk/fluid.pvd
                 ${CMAKE_CURRENT_SOURCE_DIR}/data/field_small.toml --set run.end_time=0.0055
                 --set holes.explosive=black_powder --set run.vtk_interval=0.002)
# In the Release run only (14 s sanitized): mpi.field_small_np2 runs the field bench's ranks
# sanitized, and field.black_powder its burn.
set_tests_properties(mpi.field_black_powder_np2 PROPERTIES LABELS "mpi;slow" COST 20)
# Exact restart (issue 18): stopped at several step boundaries (the settle, the shot's start,
# its middle, after the late switch), resumed, compared with the run that never stopped.
function(add_restart_test name script)
  add_test(NAME restart.${name} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${script} ${UWB}
                                        ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/${name} ${ARGN})
endfunction()
add_restart_test(exact_blast_small restart_exact.sh ${CMAKE_CURRENT_SOURCE_DIR}/data/blast_small.toml
                 "1 2 33 80" --set coupling.late_after=0.002)
# The Vieille burn (its state is the fluid's gas made so far) with its heat loss, and a plaster
# skin that seals the fluid and breaks (the faces it closes are re-made before the fluid loads).
add_restart_test(exact_blast_vieille restart_exact.sh ${CMAKE_CURRENT_SOURCE_DIR}/data/blast_small.toml
                 "2 40" --set charge.model=vieille --set bench.plaster_thickness=1e-3
                 --set bench.plaster_seals=true
                 --set charge.heat_loss=true)
# The seal that opens with its cracks' area keeps the faces it opened in the checkpoint (a crack
# that closes again leaves its face open): one stop, at 2.1 ms, when 30 of the 32 faces are open.
add_restart_test(exact_blast_crack_seal restart_exact.sh ${CMAKE_CURRENT_SOURCE_DIR}/data/blast_small.toml
                 "120" --set charge.model=vieille --set bench.plaster_thickness=1e-3
                 --set bench.plaster_seal_opens=crack_area)
add_restart_test(exact_dem_throw restart_exact.sh ${PROJECT_SOURCE_DIR}/cases/dem_throw_short.toml
                 "1 7 23")
add_restart_test(exact_fluid_tank restart_exact.sh ${PROJECT_SOURCE_DIR}/cases/fluid_charge_tank.toml
                 "1 30 60" --set fluid.end_time=0.003)
# The field bench stopped in the settle, at the shot's start, before and after the second hole
# fires (5 ms), resumed.
add_restart_test(exact_field_small restart_exact.sh ${CMAKE_CURRENT_SOURCE_DIR}/data/field_small.toml
                 "1 2 15 30")
set_tests_properties(restart.exact_field_small PROPERTIES LABELS "restart;slow")
# With black powder: each hole's gas made so far is in the checkpoint (stops before and after
# the second hole fires).
add_restart_test(exact_field_black_powder restart_exact.sh
                 ${CMAKE_CURRENT_SOURCE_DIR}/data/field_small.toml "15 30"
                 --set holes.explosive=black_powder --set run.end_time=0.007)
set_tests_properties(restart.exact_field_black_powder PROPERTIES LABELS "restart;slow")
# The fluid tank on 2 ranks (one checkpoint file a rank), stopped and resumed on 2.
add_restart_test(exact_fluid_tank_np2 restart_exact.sh ${PROJECT_SOURCE_DIR}/cases/fluid_charge_tank.toml
                 "30" --set fluid.end_time=0.002)
set_tests_properties(restart.exact_fluid_tank_np2 PROPERTIES ENVIRONMENT UWB_RANKS=2 COST 20
                     LABELS "restart;mpi;slow")
# The small blast on 2 ranks, stopped in the settle and in the shot, resumed on 2.
add_restart_test(exact_blast_small_np2 restart_exact.sh ${CMAKE_CURRENT_SOURCE_DIR}/data/blast_small.toml
                 "2 40" --set run.end_time=0.001)
set_tests_properties(restart.exact_blast_small_np2 PROPERTIES ENVIRONMENT UWB_RANKS=2 COST 20
                     LABELS "restart;mpi;slow")
# The dem kind's blocks on 2 ranks (each rank's view of the system in its checkpoint).
add_restart_test(exact_dem_blocks_np2 restart_exact.sh ${PROJECT_SOURCE_DIR}/bench/dem_throw_blocks.toml
                 "2 5" --set dem.end_time=0.003 --set dem.output.energy_interval=0.0005
                 --set dem.output.vtk_interval=0.001)
# Release run only (110 s sanitized); DemRanks.ResumesFromItsRanksCheckpointsBitForBit runs the
# ranks' checkpoint code sanitized.
set_tests_properties(restart.exact_dem_blocks_np2 PROPERTIES ENVIRONMENT UWB_RANKS=2 COST 20
                     LABELS "restart;mpi;slow")
# kill -9 at 6 random moments of the small blast (10 ms of the shot, a checkpoint every 0.5 ms),
# each resumed from its last checkpoint.
add_restart_test(kill9_blast_small kill9_resume.sh ${CMAKE_CURRENT_SOURCE_DIR}/data/blast_small.toml
                 5e-4 6 2026 --set run.end_time=0.01)
# In the Release run only (71 s sanitized: four reruns); the checkpoint code runs sanitized in
# the libraries' checkpoint tests (DemCheckpoint, CoupledCheckpoint, the fluid's and core's).
set_tests_properties(restart.exact_blast_small PROPERTIES LABELS "restart;slow")
# The Vieille variant's checkpoint differs by the burn's state only: Release run only (36 s
# sanitized).
set_tests_properties(restart.exact_blast_vieille restart.exact_blast_crack_seal PROPERTIES LABELS "restart;slow")
# Sanitized runs are ~3x slower: these stay in the Release run.
set_tests_properties(restart.exact_dem_throw restart.exact_fluid_tank restart.kill9_blast_small
                     PROPERTIES LABELS "restart;slow")
# The size rule of docs/developer-guide.md: no source file over 400 lines, no function over 80.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME style.size_rule COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check-size.py
                                      ${PROJECT_SOURCE_DIR})
# The flat-faced blocks' VTK series (a DEM case, the small blast) opened in a real ParaView
# (pvpython, python3-paraview): block count and orientations read back; skipped without it.
add_test(NAME vtk.blocks_in_paraview
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/vtk_blocks.sh ${UWB} ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/vtk_blocks ${CMAKE_CURRENT_BINARY_DIR}/blast_small)
set_tests_properties(vtk.blocks_in_paraview PROPERTIES SKIP_RETURN_CODE 77
                     FIXTURES_REQUIRED blast_small_run)
# Label viewer: the output opened in an outside program (ParaView, Chromium); the Release run
# only (20 s of the sanitized pass, spent in the viewers: the runs they open are sanitized in
# the cli, blast and validate tests).
set_tests_properties(vtk.blocks_in_paraview report.opens_in_browser report.blast_in_browser
                     PROPERTIES LABELS viewer)
# The longest of the rest, started first in a fresh build folder (Release and sanitized).
set_tests_properties(restart.kill9_blast_small PROPERTIES COST 90)
set_tests_properties(validate.dem restart.exact_blast_small validate.coupling PROPERTIES COST 60)
