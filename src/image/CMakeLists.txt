# Pure-CPU imaging: RGBA8 images, a built-in bitmap font, PNG files: our
# encoder over libdeflate (fast), stb decodes (libstb-dev provides the stb implementation, so
# nothing here defines STB_*_IMPLEMENTATION).
if(NOT TARGET PkgConfig::STB)
  pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
endif()
if(NOT TARGET PkgConfig::DEFLATE)
  pkg_check_modules(DEFLATE REQUIRED IMPORTED_TARGET libdeflate)
endif()

add_library(facsrig_image STATIC
  bitmap_font.cpp
  fxaa.cpp
  image.cpp
  png_encoder.cpp
)
target_include_directories(facsrig_image PUBLIC ${FACSRIG_INCLUDE_ROOTS})
target_link_libraries(facsrig_image PRIVATE PkgConfig::STB PkgConfig::DEFLATE)

# The FXAA filter's flat-pixel search and luma loops only vectorise at -O3
# (at -O2 the filter takes three times as long: docs/rendering.md, tenth round).
set_source_files_properties(fxaa.cpp PROPERTIES COMPILE_OPTIONS "$<$<CONFIG:Release,RelWithDebInfo>:-O3>")
