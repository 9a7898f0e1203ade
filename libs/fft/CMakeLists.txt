# libs/fft: FFT engine (FFTW), Green operators, pointwise material maps, Eyre-Milton and other
# schemes. FFTW stays private to this library.
sfrc_add_library(fft SOURCES src/field.cpp src/fftw_engine.cpp src/split_transforms.cpp src/green.cpp src/material.cpp src/solver.cpp src/settings.cpp
  PUBLIC_DEPS sfrc::core PRIVATE_DEPS PkgConfig::FFTW3 ${FFTW3_OMP_LIBRARY} OpenMP::OpenMP_CXX)
