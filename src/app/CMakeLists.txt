# The facsrig command: wires sources (API, devices, timelines) and sinks
# (renderer, recorder) around the core.
add_library(facsrig_app STATIC
  appearance_options.cpp
  cmd_run.cpp
  render_setup.cpp
  cmd_render.cpp
  cmd_inspect.cpp
  cmd_bench.cpp
  window_overlay.cpp
  render_scale_governor.cpp
  live_window.cpp
  live_front_end.cpp
  cmd_play.cpp
  cmd_heatmap.cpp
  cmd_devices.cpp
  cmd_hid_learn.cpp
  render_timeline.cpp
  cmd_check.cpp
  help_text.cpp
  profile_coverage.cpp
)
target_include_directories(facsrig_app PUBLIC ${FACSRIG_INCLUDE_ROOTS})
target_link_libraries(facsrig_app PUBLIC facsrig_core facsrig_net facsrig_model facsrig_render_offscreen facsrig_render_window facsrig_image facsrig_session facsrig_devices
                      facsrig_runtime facsrig_plugins facsrig_speech_render
                      CLI11::CLI11 Threads::Threads)

add_executable(facsrig main.cpp)
target_link_libraries(facsrig PRIVATE facsrig_app)
