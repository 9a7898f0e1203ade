sfrc_add_test(test_dem LABEL unit SOURCES test_beam.cpp test_linalg.cpp test_volumetric.cpp test_cohesive_law.cpp test_interface_links.cpp test_woodbury_system.cpp test_explicit.cpp test_extremes.cpp test_threads.cpp DEPS sfrc::dem OpenMP::OpenMP_CXX)
# Scenes run end to end on small packings (seconds each).
sfrc_add_test(test_dem_run LABEL validation SOURCES test_run.cpp test_delamination.cpp test_bending.cpp DEPS sfrc::dem)
# The plugin mechanism: sfrc-dem's own main linked with a toy bond physics and a toy scene kind
# (plugins/, one file each), run end to end by test_plugins.cpp.
add_executable(sfrc-dem-toys ${PROJECT_SOURCE_DIR}/tools/sfrc-dem/main.cpp plugins/toy_springs.cpp plugins/toy_pull.cpp)
target_link_libraries(sfrc-dem-toys PRIVATE sfrc_warnings sfrc::app sfrc::dem)
sfrc_add_test(test_dem_plugins LABEL unit SOURCES test_plugins.cpp DEPS sfrc::core sfrc::io)
target_compile_definitions(test_dem_plugins PRIVATE SFRC_DEM_TOYS="$<TARGET_FILE:sfrc-dem-toys>")
add_dependencies(test_dem_plugins sfrc-dem-toys sfrc-pack sfrc-dem)

# PETSc's distributed solves, under mpiexec with 2 processes.
if(SFRC_PETSC)
  add_executable(test_dem_mpi test_mpi.cpp)
  target_link_libraries(test_dem_mpi PRIVATE sfrc_warnings GTest::gtest sfrc::dem sfrc::parallel)
  target_compile_definitions(test_dem_mpi PRIVATE SFRC_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
                             SFRC_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SFRC_TEST_BIN_DIR="${PROJECT_BINARY_DIR}/bin")
  set_property(GLOBAL APPEND PROPERTY SFRC_TEST_TARGETS test_dem_mpi)
  add_test(NAME DemMpi.2_processes COMMAND ${SFRC_MPIEXEC} ${SFRC_MPIEXEC_FLAGS} -n 2 $<TARGET_FILE:test_dem_mpi>)
  add_test(NAME DemMpi.command_line COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mpi_cli.sh ${PROJECT_BINARY_DIR}/bin
           ${SFRC_MPIEXEC} ${SFRC_MPIEXEC_FLAGS})
  set_tests_properties(DemMpi.2_processes DemMpi.command_line PROPERTIES LABELS unit TIMEOUT 600 RUN_SERIAL TRUE
                       ENVIRONMENT "${SFRC_MPI_TEST_ENVIRONMENT}")
endif()
