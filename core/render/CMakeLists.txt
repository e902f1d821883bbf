target_sources(keyswarm_core PRIVATE
    camera.h camera.cpp
    particle_view.h
    render_settings.h render_settings.cpp
    splat_renderer.h splat_renderer.cpp
    srgb.h srgb.cpp
)
