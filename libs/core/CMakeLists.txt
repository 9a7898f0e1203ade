# libs/core: errors, units, configuration, logging, progress, RNG, hashing, elasticity basics.
set(SFRC_VERSION_CPP ${CMAKE_CURRENT_BINARY_DIR}/version.cpp)
add_custom_target(sfrc_git_revision
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DPROJECT_VERSION=${PROJECT_VERSION}
          -DINPUT=${CMAKE_CURRENT_SOURCE_DIR}/version.cpp.in -DOUTPUT=${SFRC_VERSION_CPP}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/GitRevision.cmake
  BYPRODUCTS ${SFRC_VERSION_CPP}
  COMMENT "sfrc git revision")

sfrc_add_library(core
  SOURCES src/error.cpp src/units.cpp src/config.cpp src/log.cpp src/progress.cpp src/rng.cpp
          src/hash.cpp src/json.cpp src/elasticity.cpp src/paths.cpp src/materials.cpp src/lock.cpp ${SFRC_VERSION_CPP}
  PUBLIC_DEPS spdlog::spdlog fmt::fmt
  PRIVATE_DEPS yaml-cpp)
add_dependencies(sfrc_core sfrc_git_revision)
target_compile_definitions(sfrc_core PRIVATE
  SFRC_SOURCE_DATA_DIR="${SFRC_SOURCE_DATA_DIR}" SFRC_INSTALL_DATA_DIR="${SFRC_INSTALL_DATA_DIR}")
