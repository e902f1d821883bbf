keyswarm_add_test(test_document_format SOURCES test_document_format.cpp LIBS ks::core)
keyswarm_add_test(test_document_commands SOURCES test_document_commands.cpp LIBS ks::core)
keyswarm_add_test(test_document_fuzz SOURCES test_document_fuzz.cpp LIBS ks::core)
keyswarm_add_test(test_scene_builder SOURCES test_scene_builder.cpp LIBS ks::core)
