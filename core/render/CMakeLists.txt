target_sources(keyswarm_core PRIVATE
    atomic_file.h atomic_file.cpp
    camera.h camera.cpp
    csv_writer.h csv_writer.cpp
    export_job.h export_job.cpp
    export_manifest.h export_manifest.cpp
    particle_view.h particle_view.cpp
    ply_writer.h ply_writer.cpp
    png_writer.h png_writer.cpp
    render_settings.h render_settings.cpp
    splat_renderer.h splat_renderer.cpp
    srgb.h srgb.cpp
    video_encoder.h video_encoder.cpp
)
# The splat loop takes sqrt of sums of squares (never negative): without errno bookkeeping the
# compiler can vectorise it. Results are unchanged (sqrt stays correctly rounded).
set_source_files_properties(splat_renderer.cpp TARGET_DIRECTORY keyswarm_core PROPERTIES COMPILE_OPTIONS -fno-math-errno)
