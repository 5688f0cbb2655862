# facegen: the generator of assets/face from ICT-FaceKit (see docs/face.md). Not needed to run facsrig.
# Builds inside facsrig or on its own (tools/facegen/generate.sh does the latter).
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  cmake_minimum_required(VERSION 3.25)
  project(facegen LANGUAGES CXX)
  set(CMAKE_CXX_STANDARD 20)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  set(CMAKE_CXX_EXTENSIONS OFF)
  add_compile_options(-Wall -Wextra -Wpedantic)
  find_package(nlohmann_json 3.10 REQUIRED)
  find_package(glm REQUIRED)
  find_package(PkgConfig REQUIRED)
endif()
pkg_check_modules(FACEGEN_STB REQUIRED IMPORTED_TARGET stb)
find_package(meshoptimizer 0.18 REQUIRED)  # simplifies the hidden parts, orders vertices (hidden_parts.cpp, vertex_order.cpp)

add_library(facegen_lib STATIC obj.cpp ict.cpp targets.cpp bake.cpp glb.cpp profile.cpp
  face_input.cpp face_frame.cpp generated_shapes.cpp head_materials.cpp head_triangles.cpp head_mesh.cpp
  identity_file.cpp wrinkle_map.cpp hidden_parts.cpp vertex_order.cpp)
target_include_directories(facegen_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(facegen_lib PUBLIC nlohmann_json::nlohmann_json glm::glm PRIVATE PkgConfig::FACEGEN_STB meshoptimizer::meshoptimizer)

add_executable(facegen main.cpp)
target_link_libraries(facegen PRIVATE facegen_lib)
