keyswarm_add_test(test_time_grid SOURCES test_time_grid.cpp LIBS ks::sim Qt6::Core)
keyswarm_add_test(test_sim_physics SOURCES test_sim_physics.cpp LIBS ks::sim Qt6::Core)
keyswarm_add_test(test_sim_keyframes SOURCES test_sim_keyframes.cpp LIBS ks::sim Qt6::Core)
keyswarm_add_test(test_sim_determinism SOURCES test_sim_determinism.cpp LIBS ks::sim Qt6::Core)
