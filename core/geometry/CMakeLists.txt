target_sources(keyswarm_geometry PRIVATE
    shape.h shape.cpp
    shape_error.h
    shape_validation.h shape_validation.cpp
    sampling.h sampling.cpp
    assignment.h assignment.cpp
)
