# The numerics core: namespace fcm, no LAMMPS header.
add_library(fcmcore STATIC
  contact_dance.cpp
  contact_exponential.cpp
  envelope_spreader.cpp
  fcm_options.cpp
  fcm_resistance_table.cpp
  imposed_flow.cpp
  lubrication_model.cpp
  lubrication_solver.cpp
  preconditioned_cg.cpp
  mobility.cpp
  near_pairs.cpp
  pair_tensors.cpp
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

# Unbounded-fluid computations that no run needs: the closed-form FCM pair mobility, the generator of
# the FCM resistance tables (tools/fcm_resistance_table) and spheres in a linear flow (the seed's
# few-body results). Kept off the plugin's link path.
add_library(fcmunbounded STATIC
  fcm_pair_mobility.cpp
  fcm_resistance_fit.cpp
  pair_trajectory.cpp
)
target_link_libraries(fcmunbounded PUBLIC fcmcore)
target_compile_options(fcmunbounded PRIVATE -Wall -Wextra)
