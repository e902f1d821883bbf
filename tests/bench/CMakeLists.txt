# keyswarm_bench: one executable, a case per bench_<case>.cpp (each registers itself with
# KEYSWARM_BENCH). Add a case by adding its file to this list. Not a ctest test.
add_executable(keyswarm_bench
    main.cpp bench_registry.h
    bench_step.cpp
    bench_plausibility.cpp
    bench_limits.cpp
)
foreach(extra bench_assign.cpp bench_export.cpp)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${extra})
        target_sources(keyswarm_bench PRIVATE ${extra})
    endif()
endforeach()
target_include_directories(keyswarm_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests/shared)
target_link_libraries(keyswarm_bench PRIVATE ks::sim ks::options)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench_export.cpp)
    target_link_libraries(keyswarm_bench PRIVATE ks::core)
endif()
target_compile_options(keyswarm_bench PRIVATE -ffp-contract=off)
set_target_properties(keyswarm_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
