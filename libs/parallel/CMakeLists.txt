# libs/parallel: the processes of a run (MPI under mpirun, SFRC_MPI; one process otherwise) and
# the collective operations the tools use. MPI stays private to this library.
if(SFRC_MPI)
  sfrc_add_library(parallel SOURCES src/processes.cpp src/mpi.cpp PUBLIC_DEPS sfrc::core PRIVATE_DEPS MPI::MPI_CXX)
else()
  sfrc_add_library(parallel SOURCES src/processes.cpp src/no_mpi.cpp PUBLIC_DEPS sfrc::core)
endif()
