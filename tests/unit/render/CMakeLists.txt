keyswarm_add_test(test_splat_renderer SOURCES test_splat_renderer.cpp LIBS ks::core)
