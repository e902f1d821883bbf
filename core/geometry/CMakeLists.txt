target_sources(keyswarm_geometry PRIVATE
    shape.h shape.cpp
)
