facsrig_plugin(osc SOURCES osc_plugin.cpp osc_address_space.cpp LIBS facsrig_streams)
if(FACSRIG_TESTS)
  facsrig_test(osc_tests BINARY osc_test.cpp LIBS facsrig_plugin_osc)
endif()
