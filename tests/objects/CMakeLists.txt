# tests/objects: one executable per concept; sources listed explicitly (no file(GLOB)).
causact_add_test(objects_object_event_test SOURCES object_event_test.cpp LIBS causact::objects)
causact_add_test(objects_action_recognition_test SOURCES action_recognition_test.cpp
                 LIBS causact::objects)
causact_add_test(objects_solid_mass_properties_test SOURCES solid_mass_properties_test.cpp
                 LIBS causact::objects)
causact_add_test(objects_contact_mesh_test SOURCES contact_mesh_test.cpp LIBS causact::objects)
causact_add_test(objects_cylinder_test SOURCES cylinder_test.cpp LIBS causact::objects)
causact_add_test(objects_lever_test SOURCES lever_test.cpp LIBS causact::objects)
causact_add_test(objects_door_test SOURCES door_test.cpp LIBS causact::objects)
causact_add_test(objects_squash_plates_test SOURCES squash_plates_test.cpp LIBS causact::objects)
causact_add_test(objects_scene_object_test SOURCES scene_object_test.cpp LIBS causact::objects)
causact_add_test(objects_object_catalog_test SOURCES object_catalog_test.cpp LIBS causact::objects)
causact_add_test(objects_primitive_contact_test SOURCES primitive_contact_test.cpp LIBS causact::objects)
