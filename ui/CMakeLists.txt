# The editor library (ks::ui): QtWidgets + OpenGL widgets over ks::core. The UI tests and the
# keyswarm binary link it.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/sources.cmake)
    include(${CMAKE_CURRENT_SOURCE_DIR}/sources.cmake)
endif()
