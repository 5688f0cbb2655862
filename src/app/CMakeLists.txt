# The facsrig command: wires sources (API, devices, timelines) and sinks
# (renderer, recorder) around the core.
add_library(facsrig_app STATIC
  assets.cpp
  run_options.cpp
  appearance_options.cpp
  rig_runtime.cpp
  cmd_run.cpp
  run_extensions.cpp
  au_list.cpp
  render_setup.cpp
  cmd_render.cpp
  cmd_inspect.cpp
  cmd_bench.cpp
  window_overlay.cpp
  live_window.cpp
  record_extension.cpp
  cmd_play.cpp
  cmd_heatmap.cpp
  mapping_files.cpp
  device_extension.cpp
  cmd_devices.cpp
  cmd_hid_learn.cpp
  render_timeline.cpp
)
target_include_directories(facsrig_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(facsrig_app PUBLIC facsrig_core facsrig_net facsrig_model facsrig_render facsrig_image facsrig_session facsrig_devices
                      CLI11::CLI11 Threads::Threads)
target_compile_definitions(facsrig_app PRIVATE FACSRIG_SOURCE_ASSETS="${FACSRIG_SOURCE_ASSETS}"
                                            FACSRIG_SOURCE_MAPPINGS="${PROJECT_SOURCE_DIR}/mappings")

add_executable(facsrig main.cpp)
target_link_libraries(facsrig PRIVATE facsrig_app)
