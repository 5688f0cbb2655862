# libFuzzer targets: configure a separate build with clang and -DFACSRIG_FUZZ=ON
# (tools/run-tests does this). The whole tree is instrumented by the top-level
# FACSRIG_FUZZ flags; the targets link libFuzzer's main. One target per
# external input: API datagrams, glTF models, timelines (CSV and JSON),
# OpenFace CSVs, rig profiles and mapping files.
function(facsrig_fuzz name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

facsrig_fuzz(api_fuzz facsrig_core)
facsrig_fuzz(gltf_fuzz facsrig_model facsrig_core)
facsrig_fuzz(timeline_fuzz facsrig_session)
facsrig_fuzz(openface_fuzz facsrig_session)
facsrig_fuzz(profile_fuzz facsrig_core)
facsrig_fuzz(mapping_fuzz facsrig_input)
