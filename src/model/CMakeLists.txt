# glTF 2.0 characters loaded into a CPU-side model (tinygltf; its
# implementation lives in the TinyGLTF shared library).
find_package(TinyGLTF REQUIRED)
if(NOT TARGET PkgConfig::STB)
  pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
endif()
add_library(facsrig_model STATIC
  model.cpp
  gltf_loader.cpp
  identity.cpp
)
target_include_directories(facsrig_model PUBLIC ${FACSRIG_INCLUDE_ROOTS})
target_link_libraries(facsrig_model PUBLIC glm::glm PRIVATE nlohmann_json::nlohmann_json facsrig_input_text TinyGLTF::TinyGLTF PkgConfig::STB)
