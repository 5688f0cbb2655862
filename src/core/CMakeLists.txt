# The strict-input toolkit every parser of external input uses (parse errors
# with their place, strict JSON, bounded file reading, named limits). Below
# every other library: model and net may use it without depending on the core.
add_library(facsrig_input_text STATIC
  parse_error.cpp
  strict_json.cpp
  input_file.cpp
)
target_include_directories(facsrig_input_text PUBLIC ${FACSRIG_INCLUDE_ROOTS})
target_link_libraries(facsrig_input_text PUBLIC nlohmann_json::nlohmann_json)

# The core: AU catalog, controller, dynamics, idle motion, rig profile, API.
# Links no platform library (no SDL, GL, sockets) so it is deterministic and
# testable alone.
add_library(facsrig_core STATIC
  au_catalog.cpp
  intensity.cpp
  idle_motion.cpp
  envelope.cpp
  au_controller.cpp
  still_face.cpp
  timing_json.cpp
  rig_profile.cpp
  log.cpp
  presets.cpp
  api.cpp
  au_list.cpp
  source_registry.cpp
  arkit_retarget.cpp
)
target_include_directories(facsrig_core PUBLIC ${FACSRIG_INCLUDE_ROOTS})
target_link_libraries(facsrig_core PUBLIC facsrig_input_text nlohmann_json::nlohmann_json glm::glm)
target_compile_definitions(facsrig_core PUBLIC FACSRIG_VERSION="${PROJECT_VERSION}")
