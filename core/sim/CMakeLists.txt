target_sources(keyswarm_sim PRIVATE
    time_grid.h time_grid.cpp
    animation.h animation.cpp
    auto_handles.h auto_handles.cpp
    easing.h easing.cpp
    audio_driver.h audio_driver.cpp
    region_def.h source_def.h force_def.h keyframe_def.h scene_def.h
    obstacle_def.h plausibility_def.h
    validation_error.h
    particle_buffer.h particle_buffer.cpp
    world_state.h
    weight.h
    curl_noise.h curl_noise.cpp
    thread_pool.h thread_pool.cpp
    def_limits.h
    target_cache.h target_cache.cpp
    world.h world.cpp world_validation.cpp
    world_impl.h world_emission.cpp keyframe_activation.cpp keyframe_runtime.cpp density_plan.cpp
    forces.h forces.cpp simd_clones.h integrator.h fused_kernel.h world_integrate.cpp
    world_obstacles.cpp world_plausibility.cpp world_diagnostics.cpp
    work_estimate.h work_estimate.cpp
)

# GCC 12 refuses to if-convert float selects (a < b ? x : y) in loops under the default
# -ftrapping-math, which keeps the step loops scalar. We never enable FP traps, and this flag does
# not change any computed value (unlike -ffast-math), so results stay bit-identical.
target_compile_options(keyswarm_sim PRIVATE -fno-trapping-math)
# Likewise -fno-math-errno lets sqrtf become sqrtps (same correctly rounded value; we never read errno).
target_compile_options(keyswarm_sim PRIVATE -fno-math-errno)

option(KEYSWARM_NATIVE "Build the simulator with -march=native (local builds only; not for packages)" OFF)
if(KEYSWARM_NATIVE)
    target_compile_options(keyswarm_sim PRIVATE -march=native)
endif()
