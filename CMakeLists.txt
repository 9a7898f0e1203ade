cmake_minimum_required(VERSION 3.25)
project(sfrc VERSION 0.1.0 DESCRIPTION "Multiscale modelling of short-fibre reinforced composites"
        LANGUAGES C CXX)  # C: the HDF5 C API is found through its C compiler wrapper

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SFRC_WERROR "Treat warnings as errors" OFF)
option(SFRC_BUILD_TESTS "Build the tests" ON)
option(SFRC_BUILD_BENCH "Build the benchmarks" ON)
option(SFRC_MPI "sfrc-fft under mpirun: FFTW-MPI slabs over Open MPI (libfftw3-mpi-dev, libopenmpi-dev)" ON)
option(SFRC_PETSC "The DEM's linear solves with PETSc's GAMG (petsc-dev; needs SFRC_MPI)" ON)
option(SFRC_FUZZ "Build the fuzzers of tests/fuzz (clang with -fsanitize=fuzzer-no-link: the fuzz preset)" OFF)

find_program(SFRC_CCACHE ccache)
if(SFRC_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_C_COMPILER_LAUNCHER ${SFRC_CCACHE})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${SFRC_CCACHE})
endif()

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(SfrcDependencies)
include(SfrcHelpers)

# Where tools look for data/ (materials, references) before the installed copy.
set(SFRC_SOURCE_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(SFRC_INSTALL_DATA_DIR ${CMAKE_INSTALL_FULL_DATADIR}/sfrc)

# Every library folder has its own CMakeLists.txt; targets may refer to each other in any order.
file(GLOB SFRC_LIBRARY_DIRS LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/libs/*)
foreach(dir IN LISTS SFRC_LIBRARY_DIRS)
  if(EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
add_subdirectory(tools)

if(SFRC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SFRC_BUILD_BENCH)
  add_subdirectory(bench)
endif()

install(DIRECTORY data/ DESTINATION ${CMAKE_INSTALL_DATADIR}/sfrc)
install(DIRECTORY pipelines/ DESTINATION ${CMAKE_INSTALL_DATADIR}/sfrc/pipelines)
