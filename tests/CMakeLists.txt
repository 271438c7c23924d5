find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(test_core
  core/main.cpp
  core/test_brownian_combined.cpp
  core/test_brownian_equilibrium.cpp
  core/test_brownian_lubrication.cpp
  core/test_contact_laws.cpp
  core/test_contact_relaxation.cpp
  core/test_envelope_split.cpp
  core/test_envelope_spreader.cpp
  core/test_fcm_pair_mobility.cpp
  core/test_fcm_resistance_library.cpp
  core/test_fcm_resistance_table.cpp
  core/test_lubrication_seed.cpp
  core/test_lubrication_solver.cpp
  core/test_lubrication_taper.cpp
  core/test_mobility.cpp
  core/test_neighbor_skin.cpp
  core/test_pair_tensors.cpp
  core/test_pairwise_preconditioner.cpp
  core/test_resistance_exact.cpp
  core/test_solve_plan.cpp
  core/test_suspension_solver.cpp
  core/test_thermal.cpp
  core/test_threads.cpp
)
target_link_libraries(test_core PRIVATE fcmcore fcmunbounded GTest::gtest)
target_compile_definitions(test_core PRIVATE FCM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_core DISCOVERY_TIMEOUT 30 PROPERTIES LABELS core)
# the distributed grid: the mobility, stresslet, envelope-split and lubricated solves also run on 2 and 3
# ranks, comparing against serial solves (the tests on MPI_COMM_SELF rerun as serial checks on every rank)
foreach(np 2 3)
  add_test(NAME core.mpi${np} COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${np} $<TARGET_FILE:test_core>
           --gtest_filter=Mobility.*:Thermal.Draw*:BrownianLubrication.Same*:LubricationSolver.*:PairwisePreconditioner.*:EnvelopeSplit.*:SolvePlan.*:SuspensionSolver.*)
  set_tests_properties(core.mpi${np} PROPERTIES LABELS "core;mpi" TIMEOUT 300
    ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")
endforeach()

# LAMMPS-level tests: python3 (stdlib unittest) drives build/lmp and checks its output against formulas
# evaluated independently in the test. Each file is one ctest entry.
if(FCM_BUILD_PLUGIN AND LAMMPS_BINARY_DIR)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  file(GLOB lammps_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lammps/test_*.py)
  foreach(t ${lammps_tests})
    get_filename_component(name ${t} NAME_WE)
    add_test(NAME lammps.${name} COMMAND ${Python3_EXECUTABLE} ${t} -v)
    set_tests_properties(lammps.${name} PROPERTIES LABELS lammps TIMEOUT 300
      ENVIRONMENT "FCM_LMP=${PROJECT_BINARY_DIR}/lmp;FCM_PYTHON=${PROJECT_BINARY_DIR}/lmp-python;FCM_SOURCE_DIR=${PROJECT_SOURCE_DIR};OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")
  endforeach()
endif()
