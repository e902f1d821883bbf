target_sources(keyswarm_sim PRIVATE
    rng.h
    time_grid.h time_grid.cpp
    region_def.h source_def.h force_def.h keyframe_def.h scene_def.h
    validation_error.h
    particle_buffer.h particle_buffer.cpp
    world_state.h
    world.h
)
