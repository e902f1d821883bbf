target_sources(keyswarm_core PRIVATE
    atomic_file.h atomic_file.cpp
    camera.h camera.cpp
    chunk_merge.h chunk_merge.cpp
    csv_writer.h csv_writer.cpp
    export_job.h export_job.cpp
    export_manifest.h export_manifest.cpp
    farm_plan.h farm_plan.cpp
    particle_view.h particle_view.cpp
    ply_reader.h ply_reader.cpp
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
# Frame PNGs deflate with libdeflate when it is there (Debian: libdeflate-dev), zlib otherwise.
find_package(ZLIB REQUIRED)
find_path(KEYSWARM_LIBDEFLATE_INCLUDE_DIR libdeflate.h)
find_library(KEYSWARM_LIBDEFLATE_LIBRARY deflate)
# Plain variables, not ZLIB::ZLIB: an imported target would be local to this folder.
target_include_directories(keyswarm_core PRIVATE ${ZLIB_INCLUDE_DIRS})
target_link_libraries(keyswarm_core PRIVATE ${ZLIB_LIBRARIES})
if(KEYSWARM_LIBDEFLATE_INCLUDE_DIR AND KEYSWARM_LIBDEFLATE_LIBRARY)
    target_include_directories(keyswarm_core PRIVATE ${KEYSWARM_LIBDEFLATE_INCLUDE_DIR})
    target_link_libraries(keyswarm_core PRIVATE ${KEYSWARM_LIBDEFLATE_LIBRARY})
    target_compile_definitions(keyswarm_core PRIVATE KEYSWARM_HAVE_LIBDEFLATE)
else()
    message(STATUS "libdeflate not found: frame PNGs use zlib (slower export)")
endif()
