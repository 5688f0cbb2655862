# Tests of the default head: generator pieces (synthetic inputs, no ICT data) and the committed asset.
find_package(TinyGLTF REQUIRED)

facsrig_test(face_tests SOURCES test_generator.cpp test_hidden_parts.cpp test_vertex_order.cpp test_asset.cpp
  LIBS facegen_lib facsrig_render facsrig_model facsrig_core TinyGLTF::TinyGLTF)
target_compile_definitions(face_tests PRIVATE FACE_ASSET_DIR="${FACSRIG_SOURCE_ASSETS}/face")

# The generator's command line: a missing input is reported with its file name.
add_test(NAME face.generator_missing_input COMMAND facegen ${CMAKE_CURRENT_BINARY_DIR}/no-such-dir ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(face.generator_missing_input PROPERTIES
  PASS_REGULAR_EXPRESSION "facegen: error: .*/no-such-dir/generic_neutral_mesh.obj: cannot open file")
add_test(NAME face.generator_usage COMMAND facegen)
set_tests_properties(face.generator_usage PROPERTIES PASS_REGULAR_EXPRESSION "usage: .*facegen <FaceXModel dir> <output dir>")

# The contact-sheet tiler (tools/contact-sheet.sh): usage, and a missing tile named in the error.
add_test(NAME face.contact_sheet_usage COMMAND contact-sheet)
set_tests_properties(face.contact_sheet_usage PROPERTIES PASS_REGULAR_EXPRESSION "usage: contact-sheet <out.png> <columns>")
add_test(NAME face.contact_sheet_missing_tile
  COMMAND contact-sheet ${CMAKE_CURRENT_BINARY_DIR}/sheet.png 4 title AU12=${CMAKE_CURRENT_BINARY_DIR}/no-such-tile.png)
set_tests_properties(face.contact_sheet_missing_tile PROPERTIES
  PASS_REGULAR_EXPRESSION "contact-sheet: error: .*/no-such-tile.png")
add_test(NAME face.contact_sheet_bad_columns COMMAND contact-sheet ${CMAKE_CURRENT_BINARY_DIR}/sheet.png x title a=b.png)
set_tests_properties(face.contact_sheet_bad_columns PROPERTIES PASS_REGULAR_EXPRESSION "columns: 'x' is not a number")
