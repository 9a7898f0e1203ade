# libs/fft: FFT engine (FFTW, and FFTW-MPI with SFRC_MPI), Green operators, pointwise material
# maps, Eyre-Milton and other schemes, and what sfrc-fft writes (output.cpp). FFTW stays private
# to this library; its processes are sfrc::parallel's.
if(SFRC_MPI)
  set(SFRC_FFT_MPI_SOURCES src/mpi_engine.cpp)
  set(SFRC_FFT_MPI_DEPS ${FFTW3_MPI_LIBRARY} MPI::MPI_CXX)
else()
  set(SFRC_FFT_MPI_SOURCES src/no_mpi.cpp)
  set(SFRC_FFT_MPI_DEPS "")
endif()
sfrc_add_library(fft SOURCES src/field.cpp src/fftw_engine.cpp src/split_transforms.cpp src/green.cpp src/material_grid.cpp src/solver.cpp src/settings.cpp src/output.cpp
  ${SFRC_FFT_MPI_SOURCES}
  PUBLIC_DEPS sfrc::core sfrc::parallel PRIVATE_DEPS sfrc::io PkgConfig::FFTW3 ${FFTW3_OMP_LIBRARY} OpenMP::OpenMP_CXX ${SFRC_FFT_MPI_DEPS})
