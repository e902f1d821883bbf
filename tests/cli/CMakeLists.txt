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

# Issue 15: `farm slurm --submit` on a real single-node Slurm cluster that the script starts and
# always stops (munged, slurmctld, slurmd in a temporary folder); skipped (77) without slurm-wlm
# and munge. Labelled slurm too, so it can be run (-L slurm) or left out (-LE slurm) on its own.
add_test(NAME test_cli_farm_slurm COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_farm_slurm.sh)
set_tests_properties(test_cli_farm_slurm PROPERTIES TIMEOUT 240 LABELS "cli;slurm" SKIP_RETURN_CODE 77
    ENVIRONMENT "KEYSWARM_EXE=$<TARGET_FILE:keyswarm>;KEYSWARM_SOURCE_DIR=${PROJECT_SOURCE_DIR}")

# Issue 15: the Blender add-on (packaging/blender) imports a cache the binary wrote; runs blender.
keyswarm_add_test(test_cli_blender
    SOURCES test_cli_blender.cpp cli_runner.h
    LIBS ks::core Qt6::Gui
    ENVIRONMENT ${keyswarm_cli_env}
    TIMEOUT 300)
add_dependencies(test_cli_blender keyswarm)

# Issue 15: EXR frames and VDB volumes, checked with oiiotool and Blender when installed.
keyswarm_add_test(test_cli_volumes
    SOURCES test_cli_volumes.cpp cli_runner.h
    LIBS ks::core Qt6::Gui
    ENVIRONMENT ${keyswarm_cli_env}
    TIMEOUT 300)
add_dependencies(test_cli_volumes keyswarm)

# Issue 29: a cache is read only through regular files inside its folder (links leading out,
# FIFOs, devices and bad frame entries refused at once), by the binary and by the Blender add-on;
# the messages of a full disk, an interrupted chunk and a mesh over the size limit.
keyswarm_add_test(test_cli_cache_paths
    SOURCES test_cli_cache_paths.cpp cli_runner.h hostile_caches.h
    LIBS Qt6::Core
    ENVIRONMENT ${keyswarm_cli_env}
    TIMEOUT 300)
add_dependencies(test_cli_cache_paths keyswarm)

keyswarm_add_test(test_cli_blender_refusals
    SOURCES test_cli_blender_refusals.cpp cli_runner.h hostile_caches.h
    LIBS Qt6::Core
    ENVIRONMENT ${keyswarm_cli_env}
    TIMEOUT 300)
add_dependencies(test_cli_blender_refusals keyswarm)

# Issue 29: limits bound the work (hostile mesh headers, thin extrusions, unsampleable targets,
# costly documents, a signal during a pre-roll).
keyswarm_add_test(test_cli_work_bounds
    SOURCES test_cli_work_bounds.cpp cli_runner.h
    LIBS Qt6::Core
    ENVIRONMENT ${keyswarm_cli_env}
    TIMEOUT 600)
add_dependencies(test_cli_work_bounds keyswarm)

# Issue 24: the volumetric look through the command line and the particle cache.
keyswarm_add_test(test_cli_look
    SOURCES test_cli_look.cpp cli_runner.h
    LIBS Qt6::Core
    ENVIRONMENT ${keyswarm_cli_env}
    TIMEOUT 300)
add_dependencies(test_cli_look keyswarm)

# Issue 24: motion blur, depth of field and glow end to end (from-cache and thread-count identity,
# refusals).
keyswarm_add_test(test_cli_look_effects
    SOURCES test_cli_look_effects.cpp cli_runner.h
    LIBS Qt6::Core
    ENVIRONMENT ${keyswarm_cli_env}
    TIMEOUT 300)
add_dependencies(test_cli_look_effects keyswarm)

# The soundtrack on the command line (issue 28): the test writes its WAVs with libsndfile.
keyswarm_add_test(test_cli_audio
    SOURCES test_cli_audio.cpp cli_runner.h
    LIBS Qt6::Core PkgConfig::KEYSWARM_SNDFILE
    ENVIRONMENT ${keyswarm_cli_env}
    TIMEOUT 300)
add_dependencies(test_cli_audio keyswarm)
# Issue 24: sprites (Gaussian, image with turn and spin) and motion blur through --from-cache.
keyswarm_add_test(test_cli_sprites
    SOURCES test_cli_sprites.cpp cli_runner.h
    LIBS Qt6::Gui
    ENVIRONMENT ${keyswarm_cli_env}
    TIMEOUT 600)
add_dependencies(test_cli_sprites keyswarm)

# The SVG importer's notes (left-out images, area cut off at the viewBox) printed as "note:" lines.
keyswarm_add_test(test_cli_svg_notes
    SOURCES test_cli_svg_notes.cpp cli_runner.h
    LIBS Qt6::Core
    ENVIRONMENT ${keyswarm_cli_env}
    TIMEOUT 300)
add_dependencies(test_cli_svg_notes keyswarm)
