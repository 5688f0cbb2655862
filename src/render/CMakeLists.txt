# The OpenGL 3.3 core renderer (facsrig_render) and, apart from it, its two
# context providers: OSMesa offscreen (facsrig_render_offscreen, with the
# headless OffscreenRenderer) and the SDL2 window (facsrig_render_window).
# GL entry points are loaded through whichever provider is live.
add_library(facsrig_render STATIC
  gl_api.cpp
  shaders.cpp
  shading.cpp
  camera.cpp
  camera_orbit.cpp
  pose_binding.cpp
  helper_thread.cpp
  rasteriser_threads.cpp
  morph_blender.cpp
  skinner.cpp
  facing_cull.cpp
  wrinkle_amounts.cpp
  stage_timer.cpp
  gl_program.cpp
  colour_depth_target.cpp
  surface_programs.cpp
  renderer.cpp
  renderer_cull.cpp
  appearance.cpp
)
target_include_directories(facsrig_render PUBLIC ${FACSRIG_INCLUDE_ROOTS})
target_link_libraries(facsrig_render PUBLIC facsrig_model facsrig_core facsrig_image glm::glm Threads::Threads)

# OSMesa: headers from pkg-config; the library is dlopen()ed when first needed.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
add_library(facsrig_render_offscreen STATIC osmesa_context.cpp offscreen_renderer.cpp)
target_link_libraries(facsrig_render_offscreen PUBLIC facsrig_render PRIVATE ${CMAKE_DL_LIBS})
target_include_directories(facsrig_render_offscreen PRIVATE ${OSMESA_INCLUDE_DIRS})

find_package(SDL2 REQUIRED)
add_library(facsrig_render_window STATIC sdl_window.cpp)
target_link_libraries(facsrig_render_window PUBLIC facsrig_render PRIVATE SDL2::SDL2)

# Culling's loops run every morph frame over every vertex and triangle; they
# vectorise at -O3 only (as image/fxaa.cpp).
set_source_files_properties(facing_cull.cpp PROPERTIES COMPILE_OPTIONS "$<$<CONFIG:Release,RelWithDebInfo>:-O3>")
