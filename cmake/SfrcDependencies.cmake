# Every dependency comes from Debian packages (see .ci/install-deps); nothing is downloaded.
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
find_library(FFTW3_OMP_LIBRARY NAMES fftw3_omp REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
set(HDF5_PREFER_PARALLEL FALSE)  # the serial library, beside the MPI one that petsc-dev installs
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
if(SFRC_MPI)
  find_package(MPI COMPONENTS CXX)
  find_library(FFTW3_MPI_LIBRARY NAMES fftw3_mpi)
  if(NOT MPI_CXX_FOUND OR NOT FFTW3_MPI_LIBRARY)
    message(FATAL_ERROR "SFRC_MPI=ON needs Open MPI and FFTW-MPI (apt-get install libopenmpi-dev openmpi-bin "
                        "libfftw3-mpi-dev, as .ci/install-deps does), or configure with -DSFRC_MPI=OFF")
  endif()
  find_program(SFRC_MPIEXEC NAMES mpiexec mpirun REQUIRED)
  # Tests under mpiexec: more processes than cores (2-core CI), as root (containers), without
  # the single-copy transfers that containers forbid (ptrace), time for a process ended by the
  # launcher to say so on a loaded machine (SIGTERM, then SIGKILL 10 s later), passive OpenMP waits.
  set(SFRC_MPIEXEC_FLAGS --oversubscribe)
  set(SFRC_MPI_TEST_ENVIRONMENT OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
      OMPI_MCA_btl_vader_single_copy_mechanism=none OMPI_MCA_odls_base_sigkill_timeout=10
      OMP_WAIT_POLICY=PASSIVE OMP_NUM_THREADS=1)
endif()
if(SFRC_PETSC)
  if(NOT SFRC_MPI)
    message(FATAL_ERROR "SFRC_PETSC=ON needs SFRC_MPI=ON (PETSc is built on Open MPI), or configure with -DSFRC_PETSC=OFF")
  endif()
  pkg_check_modules(PETSC IMPORTED_TARGET PETSc)
  if(NOT PETSC_FOUND)
    message(FATAL_ERROR "SFRC_PETSC=ON needs PETSc (apt-get install petsc-dev, as .ci/install-deps does), "
                        "or configure with -DSFRC_PETSC=OFF")
  endif()
endif()
if(SFRC_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
# CGAL is found in libs/geom only: it stays private to that library.

# One imported target for the HDF5 C API (the FindHDF5 variables are not a target on cmake 3.25).
if(NOT TARGET sfrc_hdf5)
  add_library(sfrc_hdf5 INTERFACE)
  target_include_directories(sfrc_hdf5 SYSTEM INTERFACE ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
  target_link_libraries(sfrc_hdf5 INTERFACE ${HDF5_C_LIBRARIES})
  target_compile_definitions(sfrc_hdf5 INTERFACE ${HDF5_C_DEFINITIONS} H5_USE_110_API)
endif()
