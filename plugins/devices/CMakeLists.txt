facsrig_plugin(devices SOURCES device_plugin.cpp mapping_files.cpp LIBS facsrig_devices)
target_compile_definitions(facsrig_plugin_devices PRIVATE FACSRIG_SOURCE_MAPPINGS="${PROJECT_SOURCE_DIR}/mappings")
