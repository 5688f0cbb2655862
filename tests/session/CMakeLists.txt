# Scripted sessions: timelines, player, recorder, OpenFace replay, heat maps,
# frame stepping and sinks; the Python client against the real binary.
facsrig_test(session_tests BINARY
  timeline_test.cpp
  player_test.cpp
  recorder_test.cpp
  openface_test.cpp
  activation_map_test.cpp
  frame_output_test.cpp
  cli_session_test.cpp
  hardening_cli_test.cpp
)
target_link_libraries(session_tests PRIVATE facsrig_session facsrig_runtime facsrig_plugins)
target_compile_definitions(session_tests PRIVATE FACSRIG_SESSION_DATA="${PROJECT_SOURCE_DIR}/tests/data/session"
                                                 FACSRIG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The Python client and the shell example against the real binary (python3 only).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME python_client
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python_client_test.py
                   $<TARGET_FILE:facsrig> ${PROJECT_SOURCE_DIR}/clients)
  set_tests_properties(python_client PROPERTIES TIMEOUT 60)
endif()
