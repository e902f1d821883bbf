target_sources(keyswarm_base PRIVATE
    rng.h
    interrupt.h
)
