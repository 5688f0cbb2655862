# The OpenGL 3.3 core renderer and its two context providers (OSMesa
# offscreen, SDL2 window). GL entry points are loaded through the provider.
# OSMesa: headers from pkg-config; the library is dlopen()ed when first needed.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(SDL2 REQUIRED)
add_library(facsrig_render STATIC
  gl_api.cpp
  osmesa_context.cpp
  sdl_window.cpp
  shaders.cpp
  shading.cpp
  camera.cpp
  camera_orbit.cpp
  pose_binding.cpp
  morph_blender.cpp
  stage_timer.cpp
  renderer.cpp
  offscreen_renderer.cpp
  appearance.cpp
)
target_include_directories(facsrig_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(facsrig_render PUBLIC facsrig_model facsrig_core facsrig_image glm::glm
                      PRIVATE SDL2::SDL2 ${CMAKE_DL_LIBS})
target_include_directories(facsrig_render PRIVATE ${OSMESA_INCLUDE_DIRS})
