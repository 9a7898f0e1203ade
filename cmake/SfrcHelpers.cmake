# Warnings every sfrc target is built with.
add_library(sfrc_warnings INTERFACE)
# -Wno-restrict: GCC 12 reports false positives inside std::string concatenation at -O3
# (GCC bug 105651).
target_compile_options(sfrc_warnings INTERFACE -Wall -Wextra -Wpedantic
                       $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>
                       $<$<BOOL:${SFRC_WERROR}>:-Werror>)

# sfrc_add_library(<name> [WHOLE] SOURCES ... [PUBLIC_DEPS ...] [PRIVATE_DEPS ...])
# Builds libs/<name> as sfrc_<name> (alias sfrc::<name>), headers in libs/<name>/include.
# WHOLE: a library of self-registering plugins (sfrc/core/registry.hpp); sfrc::<name> links every
# object file of it, also those that no other file calls.
function(sfrc_add_library name)
  cmake_parse_arguments(ARG "WHOLE" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(sfrc_${name} STATIC ${ARG_SOURCES})
  if(ARG_WHOLE)
    add_library(sfrc_${name}_whole INTERFACE)
    target_link_libraries(sfrc_${name}_whole INTERFACE "$<LINK_LIBRARY:WHOLE_ARCHIVE,sfrc_${name}>")
    add_library(sfrc::${name} ALIAS sfrc_${name}_whole)
  else()
    add_library(sfrc::${name} ALIAS sfrc_${name})
  endif()
  target_include_directories(sfrc_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(sfrc_${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE sfrc_warnings ${ARG_PRIVATE_DEPS})
  set_target_properties(sfrc_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()

# sfrc_add_tool(<name> DEPS ...): tools/<name>/main.cpp -> bin/<name>
function(sfrc_add_tool name)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  add_executable(${name} ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
  target_link_libraries(${name} PRIVATE sfrc_warnings sfrc::app ${ARG_DEPS})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
  install(TARGETS ${name} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  set_property(GLOBAL APPEND PROPERTY SFRC_TOOL_TARGETS ${name})
endfunction()

# sfrc_add_test(<name> LABEL unit|validation SOURCES ... DEPS ...): one GoogleTest program.
function(sfrc_add_test name)
  cmake_parse_arguments(ARG "" "LABEL;TIMEOUT" "SOURCES;DEPS" ${ARGN})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE sfrc_warnings GTest::gtest_main ${ARG_DEPS})
  target_compile_definitions(${name} PRIVATE
    SFRC_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
    SFRC_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SFRC_TEST_BIN_DIR="${PROJECT_BINARY_DIR}/bin")
  include(GoogleTest)
  set_property(GLOBAL APPEND PROPERTY SFRC_TEST_TARGETS ${name})
  # Passive OpenMP waits: ctest runs tests side by side on few cores.
  gtest_discover_tests(${name} PROPERTIES LABELS ${ARG_LABEL} TIMEOUT ${ARG_TIMEOUT}
                       ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE" DISCOVERY_TIMEOUT 60)
endfunction()
