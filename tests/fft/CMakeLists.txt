sfrc_add_test(test_fft LABEL unit SOURCES test_engine.cpp test_material_grid.cpp test_schemes.cpp
  DEPS sfrc::fft sfrc::meanfield)
sfrc_add_test(test_fft_validation LABEL validation SOURCES test_rev.cpp DEPS sfrc::fft sfrc::micro sfrc::meanfield)
