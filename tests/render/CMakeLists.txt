# Renderer tests: real glTF files (written at test time) and real OSMesa frames.
# Mesa keeps some allocations until exit; leak checks are off for these tests.
facsrig_test(render_tests BINARY
  test_glb.cpp
  bundled_head.cpp
  model_test.cpp
  gltf_hardening_test.cpp
  render_test.cpp
  cli_test.cpp
  shading_test.cpp
  wrinkle_amounts_test.cpp
  skinner_test.cpp
  split_work_test.cpp
  fxaa_test.cpp
  blend_ahead_test.cpp
  facing_cull_test.cpp
  cpu_cull_test.cpp
  skin_flush_test.cpp
  rasteriser_threads_test.cpp
  camera_orbit_test.cpp
  msaa_rect_test.cpp
  frame_targets_test.cpp
  render_scale_test.cpp
  LIBS facsrig_render_offscreen facsrig_model nlohmann_json::nlohmann_json
  ENV ASAN_OPTIONS=detect_leaks=0
)
