target_sources(keyswarm_core PRIVATE
    atomic_file.h atomic_file.cpp
    cache_entry.h cache_entry.cpp
    camera.h camera.cpp
    camera_motion.h camera_motion.cpp
    camera_motion_json.h camera_motion_json.cpp
    camera_path.h camera_path.cpp
    chunk_merge.h chunk_merge.cpp
    csv_writer.h csv_writer.cpp
    depth_of_field.h depth_of_field.cpp
    depth_sort.h depth_sort.cpp
    exr_passes.h exr_passes.cpp
    exr_writer.h exr_writer.cpp
    export_job.h export_job.cpp
    export_manifest.h export_manifest.cpp
    farm_plan.h farm_plan.cpp
    glow.h glow.cpp
    light_attenuation.h light_attenuation.cpp
    lights.h
    look_effects.h look_effects.cpp
    look_renderer.h look_renderer.cpp
    motion_blur.h motion_blur.cpp
    particle_view.h particle_view.cpp
    ply_reader.h ply_reader.cpp
    ply_writer.h ply_writer.cpp
    png_writer.h png_writer.cpp
    render_settings.h render_settings.cpp
    render_stop.h render_stop.cpp
    shutter_samples.h shutter_samples.cpp
    splat_renderer.h splat_renderer.cpp
    sprite.h sprite.cpp
    srgb.h srgb.cpp
    vdb_writer.h vdb_writer.cpp
    video_encoder.h video_encoder.cpp
    volumetric_shading.h volumetric_shading.cpp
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
# Float frames (OpenEXR) and volumes (OpenVDB), required. Their headers are used only inside
# exr_writer.cpp and vdb_writer.cpp. GLOBAL / a plain target: they are also needed where ks::core
# (a static library) is linked, and by the tests that read the files back.
find_package(OpenEXR 3 CONFIG REQUIRED GLOBAL)
# Not OpenVDB's own FindOpenVDB.cmake: it insists on Boost.Iostreams' development files, which
# only OpenVDB's .so uses. The library brings its dependencies; its headers need TBB's.
find_package(TBB CONFIG REQUIRED GLOBAL)
find_path(KEYSWARM_OPENVDB_INCLUDE_DIR openvdb/openvdb.h)
find_library(KEYSWARM_OPENVDB_LIBRARY openvdb)
if(NOT KEYSWARM_OPENVDB_INCLUDE_DIR OR NOT KEYSWARM_OPENVDB_LIBRARY)
    message(FATAL_ERROR "OpenVDB not found: install libopenvdb-dev (packaging/install-deps.sh)")
endif()
add_library(keyswarm_openvdb INTERFACE)
target_include_directories(keyswarm_openvdb SYSTEM INTERFACE ${KEYSWARM_OPENVDB_INCLUDE_DIR})
target_link_libraries(keyswarm_openvdb INTERFACE ${KEYSWARM_OPENVDB_LIBRARY} TBB::tbb)
target_link_libraries(keyswarm_core PRIVATE OpenEXR::OpenEXR keyswarm_openvdb)
# OpenVDB and TBB have members called foreach() and emit(), which Qt's keyword macros rewrite.
set_source_files_properties(vdb_writer.cpp TARGET_DIRECTORY keyswarm_core PROPERTIES COMPILE_DEFINITIONS QT_NO_KEYWORDS)
