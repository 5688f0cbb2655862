# The mapping engine: mapping files, transforms, banks and modes, device
# events to AU targets. Platform-free (no SDL, hidapi, libusb): devices/
# implements its DeviceSource interface.
add_library(facsrig_input STATIC
  gamepad_controls.cpp
  hid_field.cpp
  shaping.cpp
  device_match.cpp
  mapping_parser.cpp
  mapping_engine.cpp
  mapping_readout.cpp
  device_hub.cpp
  report_learner.cpp
)
target_include_directories(facsrig_input PUBLIC ${FACSRIG_INCLUDE_ROOTS})
target_link_libraries(facsrig_input PUBLIC facsrig_core)
