keyswarm_add_test(test_time_grid SOURCES test_time_grid.cpp LIBS ks::sim Qt6::Core)
