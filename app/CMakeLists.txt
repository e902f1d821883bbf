# The `keyswarm` binary: argument parsing, progress display and exit codes over ks::core, and the
# editor from ks::ui. The work itself is done by core (and ui).
add_executable(keyswarm
    main.cpp
    audio_command.h audio_command.cpp
    command_line.h command_line.cpp
    commands.h commands.cpp
    farm_command.h farm_command.cpp
    progress_reporter.h progress_reporter.cpp
    quiet_stderr.h quiet_stderr.cpp
    slurm_scripts.h slurm_scripts.cpp
    wedge_command.h wedge_command.cpp
)
target_link_libraries(keyswarm PRIVATE ks::ui ks::core Qt6::Gui ks::options)
set_target_properties(keyswarm PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
install(TARGETS keyswarm RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
