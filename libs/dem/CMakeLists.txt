# libs/dem: the cohesive-beam DEM. One folder per layer (docs/architecture.md):
#   model/ particles, materials and the model built from a specimen; bonds/ the bond physics
#   (each a BondSet, registered by name); boundary/ prescribed motions and loads; linalg/ sparse
#   matrices, multigrid, CHOLMOD; solvers/ explicit, linear-static, quasi-static; scenes/ what a
#   run does (registered by name); measure/ sensors and recorded series; run/ the run driver.
# Every .cpp under src/ is compiled: a new bond physics or scene is one file, no list to edit.
# Plugins register themselves at static initialisation, so the library is linked whole
# (sfrc::dem), or the linker would drop the files nothing calls by name.
# CHOLMOD (Debian libsuitesparse-dev) is found here and stays private to this library.
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
find_library(SUITESPARSE_CONFIG_LIBRARY suitesparseconfig REQUIRED)
file(GLOB_RECURSE SFRC_DEM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
sfrc_add_library(dem WHOLE
  SOURCES ${SFRC_DEM_SOURCES}
  PUBLIC_DEPS sfrc::core sfrc::io sfrc::pack
  PRIVATE_DEPS sfrc::geom ${CHOLMOD_LIBRARY} ${SUITESPARSE_CONFIG_LIBRARY} OpenMP::OpenMP_CXX)
target_include_directories(sfrc_dem SYSTEM PRIVATE ${CHOLMOD_INCLUDE_DIR})
# PETSc (linalg/petsc_gamg.cpp) stays private too.
if(SFRC_PETSC)
  target_link_libraries(sfrc_dem PRIVATE PkgConfig::PETSC MPI::MPI_CXX sfrc::parallel)
  target_compile_definitions(sfrc_dem PRIVATE SFRC_HAS_PETSC=1)
endif()
# The bond kernels have clones for wider vector units (beam.cpp); without contraction into fused
# multiply-adds each clone does the scalar operations and gives the same bits. No errno from sqrt
# and no floating-point traps (neither is used) let the kernels' selects vectorise.
target_compile_options(sfrc_dem PRIVATE -ffp-contract=off -fno-math-errno -fno-trapping-math)
