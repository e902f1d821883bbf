target_sources(keyswarm_sim PRIVATE
    rng.h
    time_grid.h time_grid.cpp
    region_def.h source_def.h force_def.h keyframe_def.h scene_def.h
    validation_error.h
    particle_buffer.h particle_buffer.cpp
    world_state.h
    weight.h
    curl_noise.h curl_noise.cpp
    thread_pool.h thread_pool.cpp
    world.h world.cpp world_validation.cpp
)
