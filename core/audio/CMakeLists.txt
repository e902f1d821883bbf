# Sound: decoding through libsndfile (Debian: libsndfile1-dev). Its header is used only inside
# audio_decoder.cpp.
find_package(PkgConfig REQUIRED)
pkg_check_modules(KEYSWARM_SNDFILE REQUIRED IMPORTED_TARGET GLOBAL sndfile)
target_link_libraries(keyswarm_core PRIVATE PkgConfig::KEYSWARM_SNDFILE)

target_sources(keyswarm_core PRIVATE
    audio_buffer.h audio_buffer.cpp
    audio_decoder.h audio_decoder.cpp
    audio_error.h
)
