keyswarm_add_test(test_shape_validation SOURCES test_shape_validation.cpp LIBS ks::geometry Qt6::Core)
keyswarm_add_test(test_sampling SOURCES test_sampling.cpp LIBS ks::geometry Qt6::Core)
keyswarm_add_test(test_assignment SOURCES test_assignment.cpp LIBS ks::geometry Qt6::Core)
keyswarm_add_test(test_morph SOURCES test_morph.cpp LIBS ks::geometry Qt6::Core)
