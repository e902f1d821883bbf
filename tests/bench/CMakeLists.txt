# keyswarm_bench: one executable, a case per bench_<case>.cpp (each registers itself with
# KEYSWARM_BENCH). Add a case by adding its file to this list. Not a ctest test.
add_executable(keyswarm_bench
    main.cpp bench_registry.h
    bench_step.cpp simd_reference.h simd_reference.cpp
    bench_plausibility.cpp
    bench_sampling.cpp howdy_rings.h
    bench_limits.cpp
    bench_mesh_sampling.cpp
    bench_editor_play.cpp
    bench_viewport_paint.cpp
    bench_final_look.cpp
)
foreach(extra bench_assign.cpp bench_export.cpp bench_look_effects.cpp bench_render_look.cpp)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${extra})
        target_sources(keyswarm_bench PRIVATE ${extra})
    endif()
endforeach()
target_include_directories(keyswarm_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests/shared)
target_link_libraries(keyswarm_bench PRIVATE ks::sim ks::ui ks::options)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench_export.cpp)
    target_link_libraries(keyswarm_bench PRIVATE ks::core)
endif()
target_compile_options(keyswarm_bench PRIVATE -ffp-contract=off)
target_compile_definitions(keyswarm_bench PRIVATE KEYSWARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The SIMD reference gets the engine's vectorisation flags (core/sim/CMakeLists.txt says why) and
# OpenMP for its threads (GCC's libgomp, part of the compiler; linked to the whole bench).
find_package(OpenMP REQUIRED COMPONENTS CXX)
set_source_files_properties(simd_reference.cpp PROPERTIES COMPILE_OPTIONS "-fno-trapping-math;-fno-math-errno")
target_link_libraries(keyswarm_bench PRIVATE OpenMP::OpenMP_CXX)
set_target_properties(keyswarm_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
