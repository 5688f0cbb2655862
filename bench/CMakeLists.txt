add_executable(core_bench core_bench.cpp)
target_link_libraries(core_bench PRIVATE facsrig_core facsrig_runtime benchmark::benchmark)
target_include_directories(core_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)

add_executable(input_bench input_bench.cpp)
target_link_libraries(input_bench PRIVATE facsrig_runtime facsrig_plugins facsrig_devices facsrig_devices_testing benchmark::benchmark)
target_compile_definitions(input_bench PRIVATE FACSRIG_MAPPINGS_DIR="${PROJECT_SOURCE_DIR}/mappings")

add_executable(session_bench session_bench.cpp)
target_link_libraries(session_bench PRIVATE facsrig_session benchmark::benchmark)

# Offline rendering throughput of a timeline on OSMesa (the bundled head).
add_executable(timeline_render_bench timeline_render_bench.cpp)
target_link_libraries(timeline_render_bench PRIVATE facsrig_app benchmark::benchmark)

# The default head: load, identity modes, identity switch (bake; bake + upload + frame).
add_executable(face_bench face_bench.cpp)
target_link_libraries(face_bench PRIVATE facsrig_app benchmark::benchmark)

# Speech: text-to-first-viseme latency, synthesis cost per second of speech.
add_executable(speech_bench speech_bench.cpp)
target_link_libraries(speech_bench PRIVATE facsrig_speech facsrig_plugin_speech facsrig_runtime benchmark::benchmark)

# PNG encoding (libdeflate) per level and row filter, on one rendered frame,
# and stb_image_write (the first encoder) for reference.
if(NOT TARGET PkgConfig::STB)
  pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
endif()
add_executable(png_bench png_bench.cpp)
target_link_libraries(png_bench PRIVATE facsrig_app benchmark::benchmark PkgConfig::STB)

# Stream inputs and outputs (OSC, VMC, Live Link) over loopback: latency,
# messages/s, the ARKit solve, output rates.
add_executable(streams_bench streams_bench.cpp)
target_link_libraries(streams_bench PRIVATE facsrig_plugin_osc facsrig_plugin_vmc facsrig_plugin_livelink benchmark::benchmark)
target_include_directories(streams_bench PRIVATE ${PROJECT_SOURCE_DIR}/plugins ${PROJECT_SOURCE_DIR}/plugins/streams ${PROJECT_SOURCE_DIR}/tests)

# The UDP service under floods and slow-rate load: tick rate and `get` latency.
add_executable(udp_flood_bench udp_flood_bench.cpp)
target_link_libraries(udp_flood_bench PRIVATE facsrig_app)
target_include_directories(udp_flood_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
