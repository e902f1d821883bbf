target_sources(keyswarm_core PRIVATE
    document_error.h limits.h scene_format.h change_event.h
    scene.h scene.cpp
    asset_paths.h asset_paths.cpp
    migrations.h migrations.cpp
    json_reading.h json_reading.cpp scene_enums.h
    animation_json.h animation_json.cpp
    soundtrack.h soundtrack.cpp
    fields/field.h
    fields/field_json.h fields/field_json.cpp
    fields/field_lists.h fields/field_lists.cpp
    fields/settings_fields.h fields/settings_fields.cpp
    fields/source_fields.h fields/source_fields.cpp
    fields/force_fields.h fields/force_fields.cpp
    fields/shape_fields.h fields/shape_fields.cpp
    fields/keyframe_fields.h fields/keyframe_fields.cpp
    fields/obstacle_fields.h fields/obstacle_fields.cpp
    fields/item_fields.h fields/item_fields.cpp
    json_scan.h json_scan.cpp
    scene_reader.h scene_reader.cpp
    scene_writer.h scene_writer.cpp
    scene_builder.h scene_builder.cpp
    quick_scene.h quick_scene.cpp
    examples.h examples.cpp
    templates.h templates.cpp
    bare_source.h bare_source.cpp
    export_request.h export_request.cpp
    sprite_asset.h sprite_asset.cpp
    field_path.h field_path.cpp run_stats.h run_stats.cpp
    wedge.h wedge.cpp
    asset_paths.h asset_paths.cpp
    document.h document.cpp
    item_json.h item_json.cpp
    commands/item_commands.h commands/item_commands.cpp
    commands/keyframe_commands.h commands/keyframe_commands.cpp
    commands/shape_commands.h commands/shape_commands.cpp
    commands/set_field_command.h commands/set_field_command.cpp
    commands/animation_commands.h commands/animation_commands.cpp
    commands/rename_command.h commands/rename_command.cpp
    commands/set_camera_command.h commands/set_camera_command.cpp
    commands/camera_key_commands.h commands/camera_key_commands.cpp
    commands/marker_commands.h commands/marker_commands.cpp
    commands/set_play_range_command.h commands/set_play_range_command.cpp
    commands/set_soundtrack_command.h commands/set_soundtrack_command.cpp
    commands/audio_driver_commands.h commands/audio_driver_commands.cpp
    marker.h
    commands/light_commands.h commands/light_commands.cpp
)

# The bundled examples, compiled in so the default scene needs no file on disk.
qt_add_resources(keyswarm_core keyswarm_examples
    PREFIX /examples
    BASE ${PROJECT_SOURCE_DIR}/resources/examples
    FILES
        ${PROJECT_SOURCE_DIR}/resources/examples/howdy.keyswarm
        ${PROJECT_SOURCE_DIR}/resources/examples/letter-s.keyswarm
        ${PROJECT_SOURCE_DIR}/resources/examples/image-morph.keyswarm
        ${PROJECT_SOURCE_DIR}/resources/examples/image-morph.png
        ${PROJECT_SOURCE_DIR}/resources/examples/morph-square-triangle.keyswarm
        ${PROJECT_SOURCE_DIR}/resources/examples/obstacles.keyswarm
        ${PROJECT_SOURCE_DIR}/resources/examples/torus.keyswarm
        ${PROJECT_SOURCE_DIR}/resources/examples/torus.ply
)
