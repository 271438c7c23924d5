# The LAMMPS adapters, built as fcmplugin.so against the LAMMPS headers. The LAMMPS symbols resolve at
# load time from the liblammps.so (or lmp) that loads the plugin, as in LAMMPS's examples/plugins.
add_library(fcmplugin MODULE
  fcmplugin.cpp
  fix_fcm.cpp
  fix_fcm_integrate.cpp
  fix_fcm_state.cpp
  pair_fcm_lub.cpp
)
target_include_directories(fcmplugin PRIVATE ${LAMMPS_SOURCE_DIR}/src)
target_compile_definitions(fcmplugin PRIVATE LAMMPS_SMALLBIG)
target_link_libraries(fcmplugin PRIVATE fcmcore MPI::MPI_CXX)
target_compile_options(fcmplugin PRIVATE -Wall -Wextra -Wno-unused-parameter)
set_target_properties(fcmplugin PROPERTIES PREFIX "" SUFFIX ".so"
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR} LINK_FLAGS "-rdynamic")

# build/lmp: the project's LAMMPS with the plugin found through LAMMPS_PLUGIN_PATH
if(LAMMPS_BINARY_DIR)
  if(NOT EXISTS "${LAMMPS_BINARY_DIR}/lmp")
    message(FATAL_ERROR "LAMMPS_BINARY_DIR='${LAMMPS_BINARY_DIR}' holds no lmp")
  endif()
  configure_file(${PROJECT_SOURCE_DIR}/tools/lmp.in ${PROJECT_BINARY_DIR}/lmp
    FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ
                     WORLD_EXECUTE @ONLY)
  # build/lmp-python: Debian's python3 with LAMMPS's Python module on the same liblammps.so
  configure_file(${PROJECT_SOURCE_DIR}/tools/lmp_python.in ${PROJECT_BINARY_DIR}/lmp-python
    FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ
                     WORLD_EXECUTE @ONLY)
endif()
