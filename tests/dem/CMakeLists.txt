sfrc_add_test(test_dem LABEL unit SOURCES test_beam.cpp test_cohesive_law.cpp test_interface_links.cpp test_updated_system.cpp test_explicit.cpp test_extremes.cpp DEPS sfrc::dem)
# Scenes run end to end on small packings (seconds each).
sfrc_add_test(test_dem_run LABEL validation SOURCES test_run.cpp test_delamination.cpp DEPS sfrc::dem)
