facsrig_plugin(devices SOURCES device_plugin.cpp mapping_files.cpp LIBS facsrig_devices)
