include(GoogleTest)

# One executable per area; gtest_discover_tests makes each test a ctest entry.
function(facsrig_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE GTest::gtest_main GTest::gmock)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE FACSRIG_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
                                             FACSRIG_SOURCE_ASSETS="${FACSRIG_SOURCE_ASSETS}"
                                             FACSRIG_BINARY="$<TARGET_FILE:facsrig>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "FACSRIG_ASSETS=${FACSRIG_SOURCE_ASSETS}")
endfunction()

facsrig_test(core_tests
  core/au_catalog_test.cpp
  core/dynamics_test.cpp
  core/idle_motion_test.cpp
  core/rig_profile_test.cpp
  core/api_test.cpp
  core/api_hardening_test.cpp
  core/toolkit_test.cpp
  core/envelope_test.cpp
)
target_link_libraries(core_tests PRIVATE facsrig_core)

facsrig_test(net_tests
  net/udp_api_test.cpp
  net/udp_hardening_test.cpp
  net/cli_test.cpp
)
target_link_libraries(net_tests PRIVATE facsrig_app)
add_dependencies(net_tests facsrig)

facsrig_test(image_tests image/image_test.cpp)
target_link_libraries(image_tests PRIVATE facsrig_image)
add_subdirectory(render)
add_subdirectory(session)
add_subdirectory(input)
add_subdirectory(devices)
