sfrc_add_test(test_dem LABEL unit SOURCES test_beam.cpp test_linalg.cpp test_volumetric.cpp test_cohesive_law.cpp test_interface_links.cpp test_woodbury_system.cpp test_explicit.cpp test_extremes.cpp test_threads.cpp DEPS sfrc::dem OpenMP::OpenMP_CXX)
# Scenes run end to end on small packings (seconds each).
sfrc_add_test(test_dem_run LABEL validation SOURCES test_run.cpp test_delamination.cpp test_bending.cpp DEPS sfrc::dem)
# The plugin mechanism: sfrc-dem's own main linked with a toy bond physics and a toy scene kind
# (plugins/, one file each), run end to end by test_plugins.cpp.
add_executable(sfrc-dem-toys ${PROJECT_SOURCE_DIR}/tools/sfrc-dem/main.cpp plugins/toy_springs.cpp plugins/toy_pull.cpp)
target_link_libraries(sfrc-dem-toys PRIVATE sfrc_warnings sfrc::app sfrc::dem)
sfrc_add_test(test_dem_plugins LABEL unit SOURCES test_plugins.cpp DEPS sfrc::core sfrc::io)
target_compile_definitions(test_dem_plugins PRIVATE SFRC_DEM_TOYS="$<TARGET_FILE:sfrc-dem-toys>")
add_dependencies(test_dem_plugins sfrc-dem-toys sfrc-pack sfrc-dem)
