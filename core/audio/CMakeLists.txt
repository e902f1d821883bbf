# Sound: decoding through libsndfile (Debian: libsndfile1-dev). Its header is used only inside
# audio_decoder.cpp.
find_package(PkgConfig REQUIRED)
pkg_check_modules(KEYSWARM_SNDFILE REQUIRED IMPORTED_TARGET GLOBAL sndfile)
target_link_libraries(keyswarm_core PRIVATE PkgConfig::KEYSWARM_SNDFILE)
# Analysis (onsets, tempo, FFT bands) through aubio (Debian: libaubio-dev); its header is used only
# inside audio_analysis.cpp.
pkg_check_modules(KEYSWARM_AUBIO REQUIRED IMPORTED_TARGET GLOBAL aubio)
target_link_libraries(keyswarm_core PRIVATE PkgConfig::KEYSWARM_AUBIO)

target_sources(keyswarm_core PRIVATE
    audio_analysis.h audio_analysis.cpp
    audio_buffer.h audio_buffer.cpp
    audio_decoder.h audio_decoder.cpp
    audio_error.h
)
