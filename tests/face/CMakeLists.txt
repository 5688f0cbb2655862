# Tests of the default head: generator pieces (synthetic inputs, no npm) and the committed asset.
find_package(TinyGLTF REQUIRED)
include(GoogleTest)

add_executable(face_tests test_generator.cpp test_asset.cpp)
target_link_libraries(face_tests PRIVATE facegen_lib TinyGLTF::TinyGLTF GTest::gtest_main)
target_compile_definitions(face_tests PRIVATE FACE_ASSET_DIR="${CMAKE_SOURCE_DIR}/assets/face")
gtest_discover_tests(face_tests DISCOVERY_TIMEOUT 60)
