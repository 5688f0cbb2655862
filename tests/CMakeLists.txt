# Suites by area; facsrig_test() is in cmake/FacsrigTest.cmake.

facsrig_test(core_tests
  core/au_catalog_test.cpp
  core/dynamics_test.cpp
  core/idle_motion_test.cpp
  core/rig_profile_test.cpp
  core/api_test.cpp
  core/api_hardening_test.cpp
  core/toolkit_test.cpp
  core/envelope_test.cpp
  core/source_registry_test.cpp
  core/borrow_test.cpp
  core/arkit_retarget_test.cpp
)
target_link_libraries(core_tests PRIVATE facsrig_core)

facsrig_test(net_tests BINARY
  net/udp_api_test.cpp
  net/udp_hardening_test.cpp
  net/rig_runtime_test.cpp
  net/cli_test.cpp
  LIBS facsrig_runtime facsrig_plugins
)

facsrig_test(image_tests image/image_test.cpp image/fxaa_test.cpp)
target_link_libraries(image_tests PRIVATE facsrig_image)
add_subdirectory(render)
add_subdirectory(session)
add_subdirectory(perf)
add_subdirectory(input)
add_subdirectory(devices)
add_subdirectory(app)  # install, package, facsrig check, rough edges
