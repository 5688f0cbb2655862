# Frame-rate work (docs/rendering.md): stage profiling leaves the pixels
# alone, our PNGs decode to the frame, the pipelined PNG sink writes in
# order and stops at the first failed file. Real OSMesa frames, real files.
facsrig_test(perf_tests
  stage_timer_test.cpp
  png_sink_test.cpp
  surface_programs_test.cpp
  LIBS facsrig_render_offscreen facsrig_model facsrig_session
  ENV ASAN_OPTIONS=detect_leaks=0
)
