# tests/retina: targets are listed explicitly (no file(GLOB)).
causact_add_test(retina_test SOURCES retina_test.cpp LIBS causact::retina)
causact_add_test(retina_offscreen_renderer_test SOURCES offscreen_renderer_test.cpp LIBS causact::retina)
causact_add_test(retina_png_writer_test SOURCES png_writer_test.cpp LIBS causact::retina)
causact_add_test(retina_world_test SOURCES retina_world_test.cpp LIBS causact::retina causact::control causact::objects)
causact_add_test(retina_tessellator_test SOURCES tessellator_test.cpp LIBS causact::tessellation)
