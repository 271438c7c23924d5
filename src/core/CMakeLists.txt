# The numerics core: namespace fcm, no LAMMPS header.
add_library(fcmcore STATIC
  contact_dance.cpp
  contact_exponential.cpp
  envelope_spreader.cpp
  fcm_options.cpp
  fcm_pair_mobility.cpp
  fcm_resistance_table.cpp
  imposed_flow.cpp
  lubrication_model.cpp
  lubrication_solver.cpp
  preconditioned_cg.cpp
  mobility.cpp
  near_pairs.cpp
  pair_tensors.cpp
  pair_trajectory.cpp
  periodic_box.cpp
  solve_plan.cpp
  resistance_exact.cpp
  spectral_stokes.cpp
  stresslet_solver.cpp
  suspension_solver.cpp
)
target_include_directories(fcmcore PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fcmcore PUBLIC ${FFTW3_MPI_LIBRARY} PkgConfig::FFTW3 Eigen3::Eigen MPI::MPI_CXX)
target_compile_options(fcmcore PRIVATE -Wall -Wextra)
# The core's users (plugin, tests, tools) must be compiled with the same instruction set: Eigen's
# templates are instantiated on both sides, and mixed flags break the one-definition rule.
if(FCM_NATIVE)
  target_compile_options(fcmcore PUBLIC -march=native)
endif()
