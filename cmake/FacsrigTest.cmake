# facsrig_test(NAME [BINARY] SOURCES... [LIBS ...] [ENV VAR=VALUE ...] [LABELS ...])
# One GoogleTest executable; every test in it becomes a ctest entry.
# BINARY: the tests run the facsrig binary (built first, labelled "binary").
# Every entry gets FACSRIG_ASSETS plus ENV, and LABELS.
#
# gtest_discover_tests flattens list-valued PROPERTIES (a second ENV entry
# would be lost), so the lists are set whole by a small script that ctest
# includes after the discovered tests.
include(GoogleTest)

function(facsrig_test name)
  cmake_parse_arguments(T "BINARY" "" "SOURCES;LIBS;ENV;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES} ${T_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE GTest::gtest_main GTest::gmock ${T_LIBS})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests)
  # The test files themselves at -Og: the code under test keeps its build
  # type's optimisation, and a test file compiles in about 0.65 of the time
  # it takes at -O2 (gtest's macros expand to much code that -O2 works on).
  # The suite is built twice, so this is minutes of every test run.
  target_compile_options(${name} PRIVATE $<$<CONFIG:RelWithDebInfo,Release,MinSizeRel>:-Og>)
  target_compile_definitions(${name} PRIVATE FACSRIG_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
                                             FACSRIG_SOURCE_ASSETS="${FACSRIG_SOURCE_ASSETS}"
                                             FACSRIG_BINARY="$<TARGET_FILE:facsrig>")
  set(labels ${T_LABELS})
  if(T_BINARY)
    add_dependencies(${name} facsrig)
    list(APPEND labels binary)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_LIST ${name}_TESTS)
  set(env "FACSRIG_ASSETS=${FACSRIG_SOURCE_ASSETS}" ${T_ENV})
  set(script "${CMAKE_CURRENT_BINARY_DIR}/${name}_properties.cmake")
  file(WRITE "${script}"
       "foreach(t IN LISTS ${name}_TESTS)\n"
       "  set_tests_properties(\"\${t}\" PROPERTIES ENVIRONMENT \"${env}\" LABELS \"${labels}\")\n"
       "endforeach()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${script}")
endfunction()
