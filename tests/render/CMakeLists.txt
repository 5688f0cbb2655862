# Renderer tests: real glTF files (written at test time) and real OSMesa frames.
add_executable(render_tests
  test_glb.cpp
  model_test.cpp
  gltf_hardening_test.cpp
  render_test.cpp
  cli_test.cpp
)
target_link_libraries(render_tests PRIVATE facsrig_render facsrig_model nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(render_tests PRIVATE FACSRIG_SOURCE_ASSETS="${FACSRIG_SOURCE_ASSETS}"
                                                FACSRIG_BINARY="$<TARGET_FILE:facsrig>")
add_dependencies(render_tests facsrig)
# Mesa keeps some allocations until exit; leak checks are off for these tests.
# One variable only: gtest_discover_tests splits a list in PROPERTIES at ';'.
# (Assets are found through the compiled-in source path.)
gtest_discover_tests(render_tests DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
