target_sources(keyswarm_core PRIVATE
    import_error.h
    painter_path_shape.h painter_path_shape.cpp
    text_shape.h text_shape.cpp
    svg_document.h svg_document.cpp
    svg_shape.h svg_shape.cpp
    svg_colors.h svg_colors.cpp
    image_targets.h image_targets.cpp
)
