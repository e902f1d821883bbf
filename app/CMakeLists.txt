# The `keyswarm` binary: argument parsing, progress display and exit codes over ks::core, and the
# editor from ks::ui. The work itself is done by core (and ui).
add_executable(keyswarm
    main.cpp
    command_line.h command_line.cpp
    commands.h commands.cpp
    progress_reporter.h progress_reporter.cpp
)
target_link_libraries(keyswarm PRIVATE ks::core Qt6::Gui ks::options)
# The editor's entry point (ks::ui::runEditor) is linked when the ui library provides it.
if(TARGET keyswarm_ui AND EXISTS ${PROJECT_SOURCE_DIR}/ui/editor_app.h)
    target_link_libraries(keyswarm PRIVATE ks::ui)
    target_compile_definitions(keyswarm PRIVATE KEYSWARM_WITH_EDITOR)
endif()
set_target_properties(keyswarm PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
install(TARGETS keyswarm RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
