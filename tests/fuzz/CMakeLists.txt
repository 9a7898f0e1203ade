# Fuzzers (libFuzzer, clang; the `fuzz` preset): the YAML readers of every tool with the units
# parser, and the HDF5 readers on structurally mutated files. Each runs under ctest (label fuzz)
# for SFRC_FUZZ_SECONDS from the seeds in tests/fuzz/seeds and tests/tools/cases; README.md says
# how to run them longer.
if(NOT SFRC_FUZZ)
  return()
endif()
set(SFRC_FUZZ_SECONDS 60 CACHE STRING "Seconds each fuzzer runs under ctest")

function(sfrc_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;ARGS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${name} PRIVATE ${ARG_DEPS})
  target_compile_definitions(${name} PRIVATE SFRC_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
  set(corpus ${CMAKE_CURRENT_BINARY_DIR}/${name}_corpus)
  add_test(NAME ${name}
           COMMAND ${CMAKE_COMMAND} -E env SFRC_FUZZ_SEED_FILES=${CMAKE_CURRENT_SOURCE_DIR}/seeds/files
                   ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.sh $<TARGET_FILE:${name}> ${corpus} ${SFRC_FUZZ_SECONDS} ${ARG_ARGS})
  set_tests_properties(${name} PROPERTIES LABELS fuzz TIMEOUT 3600)
endfunction()

sfrc_add_fuzzer(fuzz_config SOURCES fuzz_config.cpp
                DEPS sfrc::dem sfrc::calib sfrc::fft sfrc::micro sfrc::pack sfrc::meanfield sfrc::pipeline
                ARGS ${CMAKE_CURRENT_SOURCE_DIR}/seeds/config ${PROJECT_SOURCE_DIR}/pipelines)
sfrc_add_fuzzer(fuzz_files SOURCES fuzz_files.cpp
                DEPS sfrc::dem sfrc::micro sfrc::pack sfrc::io sfrc_hdf5)
