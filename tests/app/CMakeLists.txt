# The tool as a user meets it (issue 16): `facsrig check`, --record-devices,
# the rough edges (each test failed before its fix), and, as scripts, the
# relocated install and the Debian package.
add_executable(app_tests
  check_test.cpp
  rough_edges_test.cpp
  record_devices_test.cpp
  ${PROJECT_SOURCE_DIR}/tests/render/test_glb.cpp
)
target_link_libraries(app_tests PRIVATE facsrig_app facsrig_devices nlohmann_json::nlohmann_json GTest::gtest_main GTest::gmock)
target_include_directories(app_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests ${PROJECT_SOURCE_DIR}/tests/render)
target_compile_definitions(app_tests PRIVATE
  FACSRIG_BINARY="$<TARGET_FILE:facsrig>"
  FACSRIG_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  FACSRIG_APP_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
add_dependencies(app_tests facsrig)
# SDL and Mesa keep allocations until exit; one variable per property entry.
gtest_discover_tests(app_tests DISCOVERY_TIMEOUT 60 PROPERTIES
  ENVIRONMENT "FACSRIG_ASSETS=${FACSRIG_SOURCE_ASSETS};FACSRIG_MAPPINGS=${PROJECT_SOURCE_DIR}/mappings;SDL_VIDEODRIVER=dummy;ASAN_OPTIONS=detect_leaks=0")

# Under the sanitizer build the binary holds source paths for UBSan reports,
# so "no source-tree path in the binary" is only checked on plain builds.
if(FACSRIG_SANITIZE)
  set(plain 0)
else()
  set(plain 1)
endif()
add_test(NAME install_relocated
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${plain})
add_test(NAME deb_package
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/deb_test.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(install_relocated deb_package PROPERTIES TIMEOUT 300 ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
add_test(NAME shell_client_help COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/shell_client_test.sh ${PROJECT_SOURCE_DIR}/clients/facsrig.sh)
