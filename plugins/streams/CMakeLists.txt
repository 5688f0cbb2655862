# Helpers the stream plug-ins (osc, vmc, livelink) share: endpoint options,
# per-sender sources with the silence watchdog, bad-packet counting, the OSC
# codec (liblo), a UDP sender and the head pose <-> AU51-56 conversion.
pkg_check_modules(LIBLO REQUIRED IMPORTED_TARGET liblo)
add_library(facsrig_streams STATIC
  stream_endpoint.cpp
  stream_sources.cpp
  stream_input.cpp
  osc_codec.cpp
  udp_sender.cpp
  head_pose.cpp
  arkit_input.cpp
)
target_include_directories(facsrig_streams PUBLIC ${FACSRIG_INCLUDE_ROOTS})
target_link_libraries(facsrig_streams PUBLIC facsrig_runtime PkgConfig::LIBLO)
if(FACSRIG_TESTS)
  facsrig_test(streams_tests streams_test.cpp LIBS facsrig_streams)
endif()
