# The runtime: the live rig (simulation thread, API socket, published state),
# the plug-in interface, the session that `facsrig` and `play` share, and
# where bundled data is found. Tests and benchmarks link this, not the app.
add_library(facsrig_runtime STATIC
  assets.cpp
  run_options.cpp
  rig_runtime.cpp
  rig_session.cpp
  stop_signals.cpp
)
target_include_directories(facsrig_runtime PUBLIC ${FACSRIG_INCLUDE_ROOTS})
target_link_libraries(facsrig_runtime PUBLIC facsrig_core facsrig_net CLI11::CLI11 Threads::Threads)
