# The editor library. Its sources are listed here (not globbed) so a new file is a visible change.
add_library(keyswarm_ui STATIC
    sprite_frame.h sprite_frame.cpp
    sprite_frame_pool.h sprite_frame_pool.cpp
    view_camera.h view_camera.cpp
    instance_stream.h instance_stream.cpp
    display_stride.h display_stride.cpp
    frame_preview.h frame_preview.cpp
    final_look.h final_look.cpp
    viewport.h viewport.cpp
    timeline.h timeline.cpp
    timeline_lanes.h timeline_lanes.cpp
    timeline_scene_lanes.h timeline_scene_lanes.cpp
    timeline_markers.h timeline_markers.cpp
    timeline_keys.h timeline_keys.cpp
    timeline_waveform.h timeline_waveform.cpp
    audio_player.h audio_player.cpp
    soundtrack.h soundtrack.cpp
    status_bar.h status_bar.cpp
    import_notice.h import_notice.cpp
    window_layout.h window_layout.cpp
    checkpoint_cache.h checkpoint_cache.cpp
    simulation_worker.h simulation_worker.cpp
    playback_controller.h playback_controller.cpp
    autosave.h autosave.cpp
    undo_gesture.h undo_gesture.cpp
    undo_key_guard.h undo_key_guard.cpp
    wheel_guard.h wheel_guard.cpp
    number_format.h number_format.cpp
    canvas.h canvas.cpp
    canvas_tools/canvas_tool.h
    canvas_tools/bezier_painter.h canvas_tools/bezier_painter.cpp
    canvas_tools/pen_tool.h canvas_tools/pen_tool.cpp
    canvas_tools/node_tool.h canvas_tools/node_tool.cpp
    canvas_tools/shape_selection.h canvas_tools/shape_selection.cpp
    canvas_tools/path_operations.h canvas_tools/path_operations.cpp
    canvas_tools/shape_alignment.h canvas_tools/shape_alignment.cpp
    canvas_tools/freehand_tool.h canvas_tools/freehand_tool.cpp
    canvas_tools/snapper.h canvas_tools/snapper.cpp
    canvas_ruler.h canvas_ruler.cpp
    density_areas_editor.h density_areas_editor.cpp
    lights_editor.h lights_editor.cpp
    light_gizmos.h light_gizmos.cpp
    field_editor.h field_editor.cpp
    sound_driver_dialog.h sound_driver_dialog.cpp
    sound_driver_menu.h sound_driver_menu.cpp
    curve_editor.h curve_editor.cpp
    key_button.h key_button.cpp
    inspector.h inspector.cpp
    graph_editor/animated_fields.h graph_editor/animated_fields.cpp
    graph_editor/easing.h graph_editor/easing.cpp
    graph_editor/graph_view.h graph_editor/graph_view.cpp
    graph_editor/graph_editor.h graph_editor/graph_editor.cpp
    item_ref.h item_ref.cpp
    item_bounds.h item_bounds.cpp
    mesh_outline.h mesh_outline.cpp
    mesh_ghost.h mesh_ghost.cpp
    item_selection.h item_selection.cpp
    item_actions.h item_actions.cpp
    outliner_model.h outliner_model.cpp
    outliner.h outliner.cpp
    export_dialog.h export_dialog.cpp
    variations_dialog.h variations_dialog.cpp
    template_gallery.h template_gallery.cpp
    item_adder.h item_adder.cpp
    action_help.h action_help.cpp
    shortcuts_dialog.h shortcuts_dialog.cpp
    about_dialog.h about_dialog.cpp
    help_menu.h help_menu.cpp
    main_window.h main_window.cpp
    editor_app.h editor_app.cpp
)
add_library(ks::ui ALIAS keyswarm_ui)
target_include_directories(keyswarm_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(keyswarm_ui
    PUBLIC ks::core Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets Qt6::Multimedia
    PRIVATE Qt6::Svg ks::options)
set_target_properties(keyswarm_ui PROPERTIES AUTOMOC ON)

# Shaders and the app icon are compiled in, so the editor runs from the build tree and the .deb alike.
qt_add_resources(keyswarm_ui keyswarm_ui_resources
    PREFIX /
    BASE ${PROJECT_SOURCE_DIR}/resources
    FILES
        ${PROJECT_SOURCE_DIR}/resources/shaders/sprite.vert
        ${PROJECT_SOURCE_DIR}/resources/shaders/sprite.frag
        ${PROJECT_SOURCE_DIR}/resources/shaders/resolve.vert
        ${PROJECT_SOURCE_DIR}/resources/shaders/resolve.frag
        ${PROJECT_SOURCE_DIR}/resources/icons/keyswarm.svg
)

# Help > About shows Keyswarm's licence; Help > User Guide falls back to the source tree's docs/ when
# the program runs from its build tree (an installed one opens share/doc/keyswarm, help_menu.cpp).
qt_add_resources(keyswarm_ui keyswarm_ui_licence
    PREFIX /
    BASE ${PROJECT_SOURCE_DIR}
    FILES ${PROJECT_SOURCE_DIR}/LICENSE
)
set_source_files_properties(help_menu.cpp TARGET_DIRECTORY keyswarm_ui PROPERTIES
    COMPILE_DEFINITIONS "KEYSWARM_SOURCE_DOCS=\"${PROJECT_SOURCE_DIR}/docs\"")
set_source_files_properties(about_dialog.cpp TARGET_DIRECTORY keyswarm_ui PROPERTIES
    COMPILE_DEFINITIONS "KEYSWARM_CGAL_VERSION=\"${CGAL_VERSION}\";KEYSWARM_EIGEN_VERSION=\"${Eigen3_VERSION}\"")
