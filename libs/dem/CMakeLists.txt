# libs/dem: particles, bond laws (cohesive beams), boundary conditions, the explicit,
# linear-static and quasi-static solvers, scenes, sensors and run files (issue 7).
# CHOLMOD (Debian libsuitesparse-dev) is found here and stays private to this library.
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
find_library(SUITESPARSE_CONFIG_LIBRARY suitesparseconfig REQUIRED)
sfrc_add_library(dem
  SOURCES src/particles.cpp src/beam.cpp src/model.cpp src/boundary.cpp src/explicit.cpp src/state.cpp
          src/sparse.cpp src/amg.cpp src/cholesky.cpp src/linear_static.cpp src/material.cpp src/build.cpp
          src/scene.cpp src/sensors.cpp src/interface_links.cpp src/quasi_static.cpp src/updated_system.cpp src/run.cpp
  PUBLIC_DEPS sfrc::core sfrc::io sfrc::pack
  PRIVATE_DEPS sfrc::geom ${CHOLMOD_LIBRARY} ${SUITESPARSE_CONFIG_LIBRARY})
target_include_directories(sfrc_dem SYSTEM PRIVATE ${CHOLMOD_INCLUDE_DIR})
