# keyswarm_add_test(NAME SOURCES a.cpp ... LIBS ks::core ...)
# One QTest executable per test; runs on the offscreen platform and knows where the sources are.
# Each test is labelled with its suite (the first folder under tests/: unit, ui, cli, golden,
# packaging), and `keyswarm_<suite>_tests` builds every test of a suite, so the sanitizer build in
# CI can build and run `-L unit` alone.
function(keyswarm_add_test name)
    cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;LIBS;ENVIRONMENT" ${ARGN})
    add_executable(${name} ${ARG_SOURCES})
    target_link_libraries(${name} PRIVATE Qt6::Test ${ARG_LIBS} ks::options)
    target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests/shared)
    set_target_properties(${name} PROPERTIES AUTOMOC ON)
    add_test(NAME ${name} COMMAND ${name})
    if(NOT ARG_TIMEOUT)
        set(ARG_TIMEOUT 300)
    endif()
    file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR}/tests ${CMAKE_CURRENT_SOURCE_DIR})
    string(REGEX REPLACE "/.*" "" suite "${rel}")
    if(NOT TARGET keyswarm_${suite}_tests)
        add_custom_target(keyswarm_${suite}_tests)
    endif()
    add_dependencies(keyswarm_${suite}_tests ${name})
    set_tests_properties(${name} PROPERTIES TIMEOUT ${ARG_TIMEOUT} LABELS ${suite}
        ENVIRONMENT "QT_QPA_PLATFORM=offscreen;KEYSWARM_SOURCE_DIR=${PROJECT_SOURCE_DIR};KEYSWARM_BINARY_DIR=${PROJECT_BINARY_DIR};${ARG_ENVIRONMENT}")
endfunction()

if(KEYSWARM_BUILD_TESTS)
    add_subdirectory(unit)
    foreach(suite golden ui cli fuzz packaging python)
        if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${suite}/CMakeLists.txt)
            add_subdirectory(${suite})
        endif()
    endforeach()
endif()

if(KEYSWARM_BUILD_BENCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
    add_subdirectory(bench)
endif()
