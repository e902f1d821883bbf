target_sources(keyswarm_geometry PRIVATE
    shape.h shape.cpp
    shape_error.h
    shape_validation.h shape_validation.cpp
    shape_fit.h shape_fit.cpp
    morph.h morph.cpp
    morph_correspondence.h morph_correspondence.cpp
    ring_nesting.h ring_nesting.cpp
    polygon_union.h polygon_union.cpp
    ring_simplification.h ring_simplification.cpp
    sampling.h sampling.cpp
    assignment.h assignment.cpp
    hungarian.h hungarian.cpp
    cdt_domains.h
)
