# Device backends behind the input layer's DeviceSource interface: SDL2
# game controllers, hidapi (one backend per binary: hidraw), libusb hot-plug,
# the replay source. The test doubles are a target of their own
# (facsrig_devices_testing), never linked into the facsrig binary.
pkg_check_modules(HIDAPI REQUIRED IMPORTED_TARGET hidapi-hidraw)
pkg_check_modules(LIBUSB REQUIRED IMPORTED_TARGET libusb-1.0)
find_package(SDL2 REQUIRED)

add_library(facsrig_devices STATIC
  sdl_gamepad_source.cpp
  hidapi_backend.cpp
  libusb_hotplug.cpp
  hid_source.cpp
  replay_source.cpp
  device_recorder.cpp
)
target_include_directories(facsrig_devices PUBLIC ${FACSRIG_INCLUDE_ROOTS})
target_link_libraries(facsrig_devices PUBLIC facsrig_input PRIVATE SDL2::SDL2 PkgConfig::HIDAPI PkgConfig::LIBUSB)

add_library(facsrig_devices_testing STATIC testing/mock_hid_backend.cpp)
target_include_directories(facsrig_devices_testing PUBLIC ${FACSRIG_INCLUDE_ROOTS})
target_link_libraries(facsrig_devices_testing PUBLIC facsrig_devices)
