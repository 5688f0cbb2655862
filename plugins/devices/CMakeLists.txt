facsrig_plugin(devices SOURCES device_plugin.cpp mapping_files.cpp device_readout.cpp LIBS facsrig_devices)
