cmake_minimum_required(VERSION 3.25)

project(Keyswarm
    VERSION 0.1.0
    DESCRIPTION "Keyframed particle effects: smoke and sand that form shapes under real physics"
    HOMEPAGE_URL "https://keyswarm.invalid"
    LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# CI (which sets CI=true) builds with warnings as errors; a local build only shows them.
if(DEFINED ENV{CI} AND "$ENV{CI}")
    set(keyswarm_werror_default ON)
else()
    set(keyswarm_werror_default OFF)
endif()
option(KEYSWARM_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" ${keyswarm_werror_default})
option(KEYSWARM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(KEYSWARM_BUILD_TESTS "Build the QTest suite" ${PROJECT_IS_TOP_LEVEL})
option(KEYSWARM_BUILD_BENCH "Build keyswarm_bench" ${PROJECT_IS_TOP_LEVEL})

find_program(KEYSWARM_CCACHE ccache)
if(KEYSWARM_CCACHE)
    set(CMAKE_CXX_COMPILER_LAUNCHER ${KEYSWARM_CCACHE})
endif()

include(GNUInstallDirs)

find_package(Threads REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CGAL 5.5 REQUIRED)
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Svg Widgets OpenGL OpenGLWidgets Multimedia Test)

# Every project target links this for its warning and sanitizer flags.
add_library(keyswarm_options INTERFACE)
add_library(ks::options ALIAS keyswarm_options)
target_compile_options(keyswarm_options INTERFACE -Wall -Wextra -Wpedantic
    $<$<BOOL:${KEYSWARM_WARNINGS_AS_ERRORS}>:-Werror>)
if(KEYSWARM_SANITIZE)
    target_compile_options(keyswarm_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
        -fno-sanitize-recover=undefined)
    target_link_options(keyswarm_options INTERFACE -fsanitize=address,undefined)
endif()

add_subdirectory(core)
add_subdirectory(ui)
add_subdirectory(app)
add_subdirectory(resources)
add_subdirectory(packaging)

if(KEYSWARM_BUILD_TESTS OR KEYSWARM_BUILD_BENCH)
    enable_testing()
    add_subdirectory(tests)
endif()
