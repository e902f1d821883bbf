keyswarm_add_test(test_splat_renderer SOURCES test_splat_renderer.cpp LIBS ks::core)
keyswarm_add_test(test_exporters SOURCES test_exporters.cpp LIBS ks::core)
keyswarm_add_test(test_video_encoder SOURCES test_video_encoder.cpp LIBS ks::core)
keyswarm_add_test(test_export_job SOURCES test_export_job.cpp LIBS ks::core)
