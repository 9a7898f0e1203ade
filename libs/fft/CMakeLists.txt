# libs/fft: FFT engine (FFTW), Green operators, pointwise material maps, Eyre-Milton and other
# schemes, and what sfrc-fft writes (output.cpp). FFTW stays private to this library.
sfrc_add_library(fft SOURCES src/field.cpp src/fftw_engine.cpp src/split_transforms.cpp src/green.cpp src/material_grid.cpp src/solver.cpp src/settings.cpp src/output.cpp
  PUBLIC_DEPS sfrc::core PRIVATE_DEPS sfrc::io PkgConfig::FFTW3 ${FFTW3_OMP_LIBRARY} OpenMP::OpenMP_CXX)
