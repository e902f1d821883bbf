# Editor tests: real widgets driven by QTest. Most run on the offscreen platform (set by
# keyswarm_add_test); the viewport needs a GL 3.3 context, so its test runs under Xvfb + Mesa.

# GL tests: an X server with llvmpipe instead of the offscreen platform.
function(keyswarm_add_gl_test name)
    keyswarm_add_test(${name} ${ARGN})
    find_program(KEYSWARM_XVFB_RUN xvfb-run)
    if(KEYSWARM_XVFB_RUN)
        set_property(TEST ${name} PROPERTY ENVIRONMENT
            "QT_QPA_PLATFORM=xcb;LIBGL_ALWAYS_SOFTWARE=1;KEYSWARM_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
        add_test(NAME ${name}_xvfb COMMAND ${KEYSWARM_XVFB_RUN} -a -s "-screen 0 1280x800x24"
            $<TARGET_FILE:${name}>)
        set_tests_properties(${name}_xvfb PROPERTIES TIMEOUT 300
            ENVIRONMENT "QT_QPA_PLATFORM=xcb;LIBGL_ALWAYS_SOFTWARE=1;KEYSWARM_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
        # The plain registration would run without a display; only the Xvfb one is meaningful.
        set_tests_properties(${name} PROPERTIES DISABLED TRUE)
    endif()
endfunction()

keyswarm_add_gl_test(test_ui_viewport SOURCES test_viewport.cpp LIBS ks::ui)
keyswarm_add_gl_test(test_ui_instance_stream SOURCES test_instance_stream.cpp LIBS ks::ui)
keyswarm_add_test(test_ui_display_stride SOURCES test_display_stride.cpp LIBS ks::ui)
keyswarm_add_test(test_ui_timeline SOURCES test_timeline.cpp LIBS ks::ui)
keyswarm_add_test(test_ui_timeline_gestures SOURCES test_timeline_gestures.cpp timeline_test.h LIBS ks::ui)
keyswarm_add_test(test_ui_markers SOURCES test_markers.cpp timeline_test.h LIBS ks::ui)
keyswarm_add_test(test_ui_weight_curve SOURCES test_weight_curve.cpp LIBS ks::ui)
keyswarm_add_test(test_ui_attribute_easing SOURCES test_attribute_easing.cpp LIBS ks::ui)
keyswarm_add_test(test_ui_animation_editing SOURCES test_animation_editing.cpp timeline_test.h LIBS ks::ui)
keyswarm_add_test(test_ui_camera_animation SOURCES test_camera_animation.cpp timeline_test.h LIBS ks::ui)
keyswarm_add_test(test_ui_timeline_keys SOURCES test_timeline_keys.cpp timeline_test.h LIBS ks::ui)
keyswarm_add_test(test_ui_timeline_field_rows SOURCES test_timeline_field_rows.cpp timeline_test.h LIBS ks::ui)
keyswarm_add_test(test_ui_timeline_scene_lanes SOURCES test_timeline_scene_lanes.cpp timeline_test.h LIBS ks::ui)
keyswarm_add_test(test_ui_checkpoint_cache SOURCES test_checkpoint_cache.cpp LIBS ks::ui)
keyswarm_add_test(test_ui_playback SOURCES test_playback.cpp LIBS ks::ui)
keyswarm_add_test(test_ui_editor_scale SOURCES test_editor_scale.cpp LIBS ks::ui TIMEOUT 900)
keyswarm_add_test(test_ui_editor SOURCES test_editor.cpp LIBS ks::ui TIMEOUT 600)
keyswarm_add_gl_test(test_ui_editor_gl SOURCES test_editor_gl.cpp LIBS ks::ui)
keyswarm_add_gl_test(test_ui_final_look SOURCES test_final_look.cpp LIBS ks::ui)
# The final-look preview stops a superseded render in flight (no GL: the renderer alone).
keyswarm_add_test(test_ui_final_look_stop SOURCES test_final_look_stop.cpp LIBS ks::ui)
# Issue 25: the viewport previews the animated look at the playhead.
keyswarm_add_gl_test(test_ui_animated_look SOURCES test_animated_look.cpp LIBS ks::ui)
keyswarm_add_test(test_ui_export_dialog SOURCES test_export_dialog.cpp LIBS ks::ui)
# Issue 27: Edit > Variations... (the editor's wedge), with real clicks, Cancel and undo.
keyswarm_add_test(test_ui_variations_dialog SOURCES test_variations_dialog.cpp LIBS ks::ui TIMEOUT 600
    ENVIRONMENT "KEYSWARM_EXE=$<TARGET_FILE:keyswarm>")
add_dependencies(test_ui_variations_dialog keyswarm)
keyswarm_add_test(test_ui_inspector SOURCES test_inspector.cpp LIBS ks::ui)
keyswarm_add_test(test_ui_undo_keys SOURCES test_undo_keys.cpp LIBS ks::ui)
# Issue 24: the volumetric look's lights in the inspector, with undo.
keyswarm_add_test(test_ui_lights_editor SOURCES test_lights_editor.cpp LIBS ks::ui)
keyswarm_add_test(test_ui_sprite_inspector SOURCES test_sprite_inspector.cpp file_dialogs.h LIBS ks::ui)
keyswarm_add_test(test_ui_consistency SOURCES test_consistency.cpp LIBS ks::ui)
# Under Xvfb (xcb): the X11 key bindings are the ones that made Redo ambiguous; offscreen has others.
keyswarm_add_gl_test(test_ui_controls SOURCES test_controls.cpp LIBS ks::ui)
# Also runs `keyswarm validate` on a recovery copy (issue 29).
keyswarm_add_test(test_ui_recovery SOURCES test_recovery.cpp LIBS ks::ui TIMEOUT 300
    ENVIRONMENT "KEYSWARM_EXE=$<TARGET_FILE:keyswarm>")
add_dependencies(test_ui_recovery keyswarm)
keyswarm_add_test(test_ui_outliner SOURCES test_outliner.cpp authoring_fixture.h LIBS ks::ui)
keyswarm_add_test(test_ui_clipboard SOURCES test_clipboard.cpp authoring_fixture.h LIBS ks::ui)
keyswarm_add_test(test_ui_source_tools SOURCES test_source_tools.cpp authoring_fixture.h LIBS ks::ui)
keyswarm_add_test(test_ui_authoring SOURCES test_authoring.cpp LIBS ks::ui TIMEOUT 600)
keyswarm_add_test(test_ui_words SOURCES test_words.cpp authoring_fixture.h LIBS ks::ui)
keyswarm_add_test(test_ui_canvas_gestures SOURCES test_canvas_gestures.cpp authoring_fixture.h LIBS ks::ui)
keyswarm_add_test(test_ui_canvas_tools SOURCES test_canvas_tools.cpp canvas_test.h authoring_fixture.h LIBS ks::ui)
# Issue 26: multi-selection, Boolean operations, Object to Path.
keyswarm_add_test(test_ui_path_operations SOURCES test_path_operations.cpp canvas_test.h authoring_fixture.h LIBS ks::ui)
keyswarm_add_test(test_ui_freehand_snap SOURCES test_freehand_snap.cpp canvas_test.h authoring_fixture.h LIBS ks::ui)
keyswarm_add_test(test_ui_light_gizmos SOURCES test_light_gizmos.cpp canvas_test.h authoring_fixture.h LIBS ks::ui)

# The real editor binary as a child process under Xvfb with a real window manager (openbox, started
# by with_window_manager.sh), driven by wmctrl and xdotool: where the window manager matters.
keyswarm_add_test(test_ui_window_layout SOURCES test_window_layout.cpp LIBS Qt6::Core TIMEOUT 600
    ENVIRONMENT "KEYSWARM_EXE=$<TARGET_FILE:keyswarm>")
add_dependencies(test_ui_window_layout keyswarm)
find_program(KEYSWARM_XVFB_RUN xvfb-run)
if(KEYSWARM_XVFB_RUN)
    add_test(NAME test_ui_window_layout_xvfb COMMAND ${KEYSWARM_XVFB_RUN} -a -s "-screen 0 1280x800x24"
        ${CMAKE_CURRENT_SOURCE_DIR}/with_window_manager.sh $<TARGET_FILE:test_ui_window_layout>)
    set_tests_properties(test_ui_window_layout_xvfb PROPERTIES TIMEOUT 600 LABELS ui SKIP_RETURN_CODE 77
        ENVIRONMENT "QT_QPA_PLATFORM=xcb;LIBGL_ALWAYS_SOFTWARE=1;KEYSWARM_SOURCE_DIR=${PROJECT_SOURCE_DIR};KEYSWARM_EXE=$<TARGET_FILE:keyswarm>")
    set_tests_properties(test_ui_window_layout PROPERTIES DISABLED TRUE)
endif()
# Issue 28: the soundtrack in the editor (the test writes its sound files with libsndfile).
keyswarm_add_test(test_ui_soundtrack SOURCES test_soundtrack.cpp file_dialogs.h LIBS ks::ui PkgConfig::KEYSWARM_SNDFILE)
keyswarm_add_test(test_ui_sound_drivers SOURCES test_sound_drivers.cpp timeline_test.h LIBS ks::ui PkgConfig::KEYSWARM_SNDFILE)

# The status bar, toolbars and command names at 1024 and 1280 px; SVG import notes in the editor.
keyswarm_add_test(test_ui_editor_chrome SOURCES test_editor_chrome.cpp file_dialogs.h LIBS ks::ui)
