# The tool as a user meets it : `facsrig check`, --record-devices,
# the rough edges users met (each test failed before its fix), and, as scripts, the
# relocated install and the Debian package.
# SDL and Mesa keep allocations until exit.
facsrig_test(app_tests BINARY
  bench_command_test.cpp
  check_test.cpp
  rough_edges_test.cpp
  record_devices_test.cpp
  render_scale_governor_test.cpp
  ${PROJECT_SOURCE_DIR}/tests/render/test_glb.cpp
  LIBS facsrig_app facsrig_plugins facsrig_devices nlohmann_json::nlohmann_json
  ENV FACSRIG_MAPPINGS=${PROJECT_SOURCE_DIR}/mappings SDL_VIDEODRIVER=dummy ASAN_OPTIONS=detect_leaks=0
)
target_include_directories(app_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/render)
target_compile_definitions(app_tests PRIVATE
  FACSRIG_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  FACSRIG_APP_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")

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

# The control panel in the whole rig: the bundled head rendered beside it, the
# appearance commands, the devices plug-in's live readings (SDL offscreen, llvmpipe).
facsrig_test(panel_live_tests panel_live_test.cpp
  LIBS facsrig_app facsrig_plugins
  ENV FACSRIG_MAPPINGS=${PROJECT_SOURCE_DIR}/mappings SDL_VIDEODRIVER=offscreen ASAN_OPTIONS=detect_leaks=0)
