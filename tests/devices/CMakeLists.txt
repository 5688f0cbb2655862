# The device layer: the real SDL2 path through SDL's virtual joystick, the
# HID path through the mock backend, replay files, hid-learn, and the
# facsrig binary end to end.
facsrig_test(devices_tests BINARY
  sdl_virtual_pad_test.cpp
  hid_source_test.cpp
  replay_test.cpp
  hid_learn_test.cpp
  cli_devices_test.cpp
  device_plugin_test.cpp
  LIBS facsrig_runtime facsrig_plugins facsrig_devices facsrig_devices_testing facsrig_app SDL2::SDL2
  # SDL keeps allocations until exit; LeakSanitizer would report them.
  ENV SDL_VIDEODRIVER=dummy ASAN_OPTIONS=detect_leaks=0 FACSRIG_MAPPINGS=${PROJECT_SOURCE_DIR}/mappings
)
find_package(SDL2 REQUIRED)
target_compile_definitions(devices_tests PRIVATE FACSRIG_MAPPINGS_DIR="${PROJECT_SOURCE_DIR}/mappings"
                                                 FACSRIG_DEVICE_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
target_include_directories(devices_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/input ${PROJECT_SOURCE_DIR}/tests/net)
