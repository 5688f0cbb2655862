add_executable(core_bench core_bench.cpp)
target_link_libraries(core_bench PRIVATE facsrig_core facsrig_app benchmark::benchmark)
target_include_directories(core_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
