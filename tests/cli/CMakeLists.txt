# End-to-end tests of the `keyswarm` binary: each runs the built executable with QProcess.
set(keyswarm_cli_env "KEYSWARM_EXE=$<TARGET_FILE:keyswarm>")

keyswarm_add_test(test_cli_basics
    SOURCES test_cli_basics.cpp cli_runner.h
    LIBS Qt6::Core
    ENVIRONMENT ${keyswarm_cli_env}
    TIMEOUT 300)
add_dependencies(test_cli_basics keyswarm)

keyswarm_add_test(test_cli_render
    SOURCES test_cli_render.cpp cli_runner.h
    LIBS ks::core Qt6::Gui
    ENVIRONMENT ${keyswarm_cli_env}
    TIMEOUT 600)
add_dependencies(test_cli_render keyswarm)

# The progress display is plain code of the app; it is compiled into its test directly.
keyswarm_add_test(test_cli_progress
    SOURCES test_cli_progress.cpp ${PROJECT_SOURCE_DIR}/app/progress_reporter.cpp
    LIBS Qt6::Core)
target_include_directories(test_cli_progress PRIVATE ${PROJECT_SOURCE_DIR}/app)

keyswarm_add_test(test_cli_farm
    SOURCES test_cli_farm.cpp cli_runner.h
    LIBS ks::core Qt6::Gui
    ENVIRONMENT ${keyswarm_cli_env}
    TIMEOUT 600)
add_dependencies(test_cli_farm keyswarm)

# Issue 13: bounded work, a cache confined to its folder, one answer per kind of failure.
keyswarm_add_test(test_cli_bounds
    SOURCES test_cli_bounds.cpp cli_runner.h
    LIBS ks::core Qt6::Gui
    ENVIRONMENT ${keyswarm_cli_env}
    TIMEOUT 300)
add_dependencies(test_cli_bounds keyswarm)

# Issue 15: EXR frames and VDB volumes, checked with oiiotool and Blender when installed.
keyswarm_add_test(test_cli_volumes
    SOURCES test_cli_volumes.cpp cli_runner.h
    LIBS ks::core Qt6::Gui
    ENVIRONMENT ${keyswarm_cli_env}
    TIMEOUT 300)
add_dependencies(test_cli_volumes keyswarm)
