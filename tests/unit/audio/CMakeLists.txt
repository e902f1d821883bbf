# The test writes its sound files with libsndfile itself (real files, every format it decodes).
keyswarm_add_test(test_audio_decoder SOURCES test_audio_decoder.cpp LIBS ks::core PkgConfig::KEYSWARM_SNDFILE)
keyswarm_add_test(test_audio_analysis SOURCES test_audio_analysis.cpp LIBS ks::core PkgConfig::KEYSWARM_SNDFILE)
keyswarm_add_test(test_audio_drivers SOURCES test_audio_drivers.cpp LIBS ks::core PkgConfig::KEYSWARM_SNDFILE)
keyswarm_add_test(test_audio_vector_drivers SOURCES test_audio_vector_drivers.cpp LIBS ks::core PkgConfig::KEYSWARM_SNDFILE)
