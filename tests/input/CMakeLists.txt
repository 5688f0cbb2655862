# The mapping engine alone: mapping files, transforms, banks, modes, HID fields.
facsrig_test(input_tests
  shaping_test.cpp
  mapping_parser_test.cpp
  mapping_engine_test.cpp
  report_learner_test.cpp
)
target_link_libraries(input_tests PRIVATE facsrig_input)
target_compile_definitions(input_tests PRIVATE FACSRIG_MAPPINGS_DIR="${PROJECT_SOURCE_DIR}/mappings")
