target_sources(keyswarm_sim PRIVATE
    rng.h
    time_grid.h time_grid.cpp
)
