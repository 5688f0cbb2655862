facsrig_plugin(livelink SOURCES livelink_plugin.cpp livelink_packet.cpp LIBS facsrig_streams)
if(FACSRIG_TESTS)
  facsrig_test(livelink_tests BINARY livelink_test.cpp LIBS facsrig_plugin_livelink)
endif()
