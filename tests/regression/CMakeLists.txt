# The same-bits guard of every refactoring: small runs of the tools, hashed (test_same_bits.cpp).
sfrc_add_test(test_same_bits LABEL regression TIMEOUT 600 SOURCES test_same_bits.cpp DEPS sfrc::core sfrc_hdf5 yaml-cpp)
string(TOUPPER "${CMAKE_BUILD_TYPE}" SFRC_BUILD_TYPE_UPPER)
target_compile_definitions(test_same_bits PRIVATE
  SFRC_BUILD_FLAGS="${CMAKE_BUILD_TYPE} ${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${SFRC_BUILD_TYPE_UPPER}}")
get_property(SFRC_TOOLS GLOBAL PROPERTY SFRC_TOOL_TARGETS)
add_dependencies(test_same_bits ${SFRC_TOOLS})

# Killed runs resumed or rerun give the bits of an uninterrupted one (test_kill.cpp).
sfrc_add_test(test_kill LABEL regression TIMEOUT 600 SOURCES test_kill.cpp DEPS sfrc::core sfrc_hdf5)
add_dependencies(test_kill ${SFRC_TOOLS})
