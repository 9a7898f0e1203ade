sfrc_add_test(test_fft LABEL unit SOURCES test_engine.cpp test_material_grid.cpp test_schemes.cpp
  DEPS sfrc::fft sfrc::meanfield)
sfrc_add_test(test_fft_validation LABEL validation SOURCES test_rev.cpp DEPS sfrc::fft sfrc::micro sfrc::meanfield)

# The distributed schemes, under mpiexec (2 and 3 processes: even and uneven slabs).
if(SFRC_MPI)
  add_executable(test_fft_mpi test_mpi.cpp)
  target_link_libraries(test_fft_mpi PRIVATE sfrc_warnings GTest::gtest sfrc::fft)
  set_property(GLOBAL APPEND PROPERTY SFRC_TEST_TARGETS test_fft_mpi)
  # Alone (RUN_SERIAL): processes beyond the cores wait for each other's time slices. Three
  # processes (uneven slabs) run the lighter cases.
  add_test(NAME FftMpi.2_processes COMMAND ${SFRC_MPIEXEC} ${SFRC_MPIEXEC_FLAGS} -n 2 $<TARGET_FILE:test_fft_mpi>)
  add_test(NAME FftMpi.3_processes COMMAND ${SFRC_MPIEXEC} ${SFRC_MPIEXEC_FLAGS} -n 3 $<TARGET_FILE:test_fft_mpi>
           --gtest_filter=-FftMpi.DistributedSchemesGiveTheSingleProcessTensor)
  set_tests_properties(FftMpi.2_processes FftMpi.3_processes PROPERTIES LABELS unit TIMEOUT 300 RUN_SERIAL TRUE
                       ENVIRONMENT "${SFRC_MPI_TEST_ENVIRONMENT}")
  add_test(NAME FftMpi.command_line COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mpi_cli.sh ${PROJECT_BINARY_DIR}/bin
           ${SFRC_MPIEXEC} ${SFRC_MPIEXEC_FLAGS})
  set_tests_properties(FftMpi.command_line PROPERTIES LABELS unit TIMEOUT 300 RUN_SERIAL TRUE
                       ENVIRONMENT "${SFRC_MPI_TEST_ENVIRONMENT}")
endif()
