keyswarm_add_test(test_splat_renderer SOURCES test_splat_renderer.cpp LIBS ks::core)
keyswarm_add_test(test_exporters SOURCES test_exporters.cpp LIBS ks::core)
keyswarm_add_test(test_video_encoder SOURCES test_video_encoder.cpp LIBS ks::core)
keyswarm_add_test(test_export_job SOURCES test_export_job.cpp LIBS ks::core)
keyswarm_add_test(test_farm_plan SOURCES test_farm_plan.cpp LIBS ks::core)

# Issue 15: float frames and volumes, read back with the libraries themselves.
keyswarm_add_test(test_exr_writer SOURCES test_exr_writer.cpp LIBS ks::core OpenEXR::OpenEXR)
keyswarm_add_test(test_vdb_writer SOURCES test_vdb_writer.cpp LIBS ks::core keyswarm_openvdb)
# OpenVDB and TBB have members called foreach() and emit(), which Qt's keyword macros rewrite.
target_compile_definitions(test_vdb_writer PRIVATE QT_NO_KEYWORDS)
keyswarm_add_test(test_export_float_outputs SOURCES test_export_float_outputs.cpp LIBS ks::core)
keyswarm_add_test(test_camera_motion SOURCES test_camera_motion.cpp LIBS ks::core)
keyswarm_add_test(test_look_effects SOURCES test_look_effects.cpp LIBS ks::core)
keyswarm_add_test(test_exr_passes SOURCES test_exr_passes.cpp LIBS ks::core OpenEXR::OpenEXR)
# Issue 24: the volumetric look (lights, self-shadowing, over compositing).
keyswarm_add_test(test_volumetric_shading SOURCES test_volumetric_shading.cpp LIBS ks::core)
# Issue 24: the sprite footprints (disc, Gaussian, image with rotation and spin).
keyswarm_add_test(test_sprites SOURCES test_sprites.cpp LIBS ks::core)
# Motion blur streaks stay continuous at any speed (instants adapt to each particle's travel).
keyswarm_add_test(test_motion_blur_streaks SOURCES test_motion_blur_streaks.cpp LIBS ks::core)
# The final-look preview's stop: a render stopped from another thread ends with no picture.
keyswarm_add_test(test_render_stop SOURCES test_render_stop.cpp LIBS ks::core)
