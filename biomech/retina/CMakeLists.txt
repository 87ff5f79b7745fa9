# biomech/retina: targets are listed explicitly (no file(GLOB)).
# causact::tessellation: decorative geometry as triangle, line and point lists (Simbody only).
add_library(causact_tessellation
  tessellator.cpp
)
add_library(causact::tessellation ALIAS causact_tessellation)
target_include_directories(causact_tessellation PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(causact_tessellation
  PUBLIC causact_simbody
  PRIVATE causact_warnings
)

# causact::retina: the simulated retina and off-screen pictures. OSMesa and libpng are
# visible in this target only (linked PRIVATE; no GL in the public headers).
add_library(causact_retina
  offscreen_renderer.cpp
  png_writer.cpp
  retina.cpp
)
add_library(causact::retina ALIAS causact_retina)
target_include_directories(causact_retina PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(causact_retina
  PUBLIC causact_simbody
  PRIVATE causact::tessellation PkgConfig::OSMESA PNG::PNG causact_warnings
)
