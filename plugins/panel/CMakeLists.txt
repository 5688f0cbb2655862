# The control panel: Dear ImGui (libimgui-dev, whose libimgui.a holds the SDL2
# and OpenGL 3 backends) on the live window's SDL2 + OpenGL 3.3 context.
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
find_package(SDL2 REQUIRED)
facsrig_plugin(panel
  SOURCES panel_plugin.cpp panel_link.cpp panel_front_end.cpp panel_view.cpp au_sliders.cpp
          expression_controls.cpp session_controls.cpp
          file_listing.cpp file_browser.cpp
  LIBS facsrig_session PkgConfig::IMGUI SDL2::SDL2 ${CMAKE_DL_LIBS})
if(FACSRIG_TESTS)
  facsrig_test(panel_tests panel_test.cpp
    LIBS facsrig_plugin_panel facsrig_render_window
    ENV SDL_VIDEODRIVER=offscreen ASAN_OPTIONS=detect_leaks=0)
endif()
if(FACSRIG_TESTS)
  facsrig_test(panel_cli_tests BINARY panel_cli_test.cpp
    LIBS facsrig_image
    ENV ASAN_OPTIONS=detect_leaks=0)
endif()
