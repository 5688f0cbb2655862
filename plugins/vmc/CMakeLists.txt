facsrig_plugin(vmc SOURCES vmc_plugin.cpp vmc_receiver.cpp vrm_presets.cpp LIBS facsrig_streams)
if(FACSRIG_TESTS)
  facsrig_test(vmc_tests BINARY vmc_test.cpp LIBS facsrig_plugin_vmc)
endif()
