# libFuzzer targets: configure a separate build with clang and -DFACSRIG_FUZZ=ON
# (tools/run-tests does this). The whole tree is instrumented by the top-level
# FACSRIG_FUZZ flags; the targets link libFuzzer's main.
add_executable(api_fuzz api_fuzz.cpp)
target_link_libraries(api_fuzz PRIVATE facsrig_core)
target_link_options(api_fuzz PRIVATE -fsanitize=fuzzer)
