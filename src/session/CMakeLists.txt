# Scripted sessions: timelines (CSV/JSON), the timeline player, the recorder,
# OpenFace replay, activation maps (heat maps) and offline frame stepping.
# Depends on the core (and the CPU image library for heat-map and frame
# images); links no platform library.
add_library(facsrig_session STATIC
  text_table.cpp
  timeline.cpp
  timeline_player.cpp
  frame_stepper.cpp
  timeline_render.cpp
  recorder.cpp
  openface.cpp
  performance.cpp
  activation_map.cpp
  activation_map_image.cpp
  frame_sink.cpp
  png_directory_sink.cpp
  progress_bar.cpp
)
target_include_directories(facsrig_session PUBLIC ${FACSRIG_INCLUDE_ROOTS})
target_link_libraries(facsrig_session PUBLIC facsrig_core facsrig_image Threads::Threads)
