# TEMPLATE: built and tested, but left out of plugin_table.cpp.
facsrig_plugin(template TEMPLATE SOURCES template_plugin.cpp)
if(FACSRIG_TESTS)
  facsrig_test(template_plugin_tests template_plugin_test.cpp LIBS facsrig_plugin_template)
endif()
