# The device layer: the real SDL2 path through SDL's virtual joystick, the
# HID path through the mock backend, replay files, hid-learn, and the
# facsrig binary end to end.
# Not facsrig_test(): these tests need their own ENVIRONMENT (below).
add_executable(devices_tests
  sdl_virtual_pad_test.cpp
  hid_source_test.cpp
  replay_test.cpp
  hid_learn_test.cpp
  cli_devices_test.cpp
  device_extension_test.cpp
)
find_package(SDL2 REQUIRED)
target_link_libraries(devices_tests PRIVATE facsrig_app facsrig_devices SDL2::SDL2 GTest::gtest_main GTest::gmock)
target_compile_definitions(devices_tests PRIVATE FACSRIG_BINARY="$<TARGET_FILE:facsrig>")
target_compile_definitions(devices_tests PRIVATE FACSRIG_MAPPINGS_DIR="${PROJECT_SOURCE_DIR}/mappings"
                                                 FACSRIG_DEVICE_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
target_include_directories(devices_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests ${PROJECT_SOURCE_DIR}/tests/input ${PROJECT_SOURCE_DIR}/tests/net)
add_dependencies(devices_tests facsrig)
# SDL keeps allocations until exit; LeakSanitizer would report them.
gtest_discover_tests(devices_tests DISCOVERY_TIMEOUT 60 PROPERTIES
  ENVIRONMENT "FACSRIG_ASSETS=${FACSRIG_SOURCE_ASSETS};SDL_VIDEODRIVER=dummy;ASAN_OPTIONS=detect_leaks=0")
