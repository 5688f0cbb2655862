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
