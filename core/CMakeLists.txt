# The engine. Four libraries, dependency one way: base <- geometry <- sim <- core.
#   keyswarm_base     (ks::base):     header-only, std only (the counter-based random streams)
#   keyswarm_geometry (ks::geometry): std, Eigen, CGAL (CGAL only inside geometry/*.cpp)
#   keyswarm_sim      (ks::sim):      std, Eigen, ks::geometry; never Qt
#   keyswarm_core     (ks::core):     ks::sim, Qt6::Core, Qt6::Gui, Qt6::Svg; never Widgets or OpenGL
# Each folder lists its own sources with target_sources().

# Position-independent, so that the Python module (core/python) can link the libraries into a
# shared object (Debian's default PIE code cannot: thread-locals and libc's data are reached
# PC-relative). -fno-semantic-interposition keeps PIC's one cost away: calls within a library
# still inline as in PIE code. Neither changes floating-point semantics. The sanitized build has no
# Python module (core/python), so it keeps the default code.
if(NOT KEYSWARM_SANITIZE)
    set(CMAKE_POSITION_INDEPENDENT_CODE ON)
    add_compile_options(-fno-semantic-interposition)
endif()

add_library(keyswarm_base INTERFACE)
add_library(ks::base ALIAS keyswarm_base)
target_include_directories(keyswarm_base INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})

add_library(keyswarm_geometry STATIC)
add_library(ks::geometry ALIAS keyswarm_geometry)
target_include_directories(keyswarm_geometry PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(keyswarm_geometry PUBLIC ks::base Eigen3::Eigen ks::options PRIVATE CGAL::CGAL)
target_compile_options(keyswarm_geometry PRIVATE -ffp-contract=off)

add_library(keyswarm_sim STATIC)
add_library(ks::sim ALIAS keyswarm_sim)
target_include_directories(keyswarm_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(keyswarm_sim PUBLIC ks::base ks::geometry Eigen3::Eigen Threads::Threads ks::options)
# Results must not depend on whether the compiler fuses a*b+c (bit-identical frames).
target_compile_options(keyswarm_sim PRIVATE -ffp-contract=off)

add_library(keyswarm_core STATIC)
add_library(ks::core ALIAS keyswarm_core)
target_include_directories(keyswarm_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(keyswarm_core PUBLIC ks::sim Qt6::Core Qt6::Gui PRIVATE Qt6::Svg)
target_compile_options(keyswarm_core PRIVATE -ffp-contract=off)
target_compile_definitions(keyswarm_core PRIVATE KEYSWARM_VERSION="${PROJECT_VERSION}")
set_target_properties(keyswarm_core PROPERTIES AUTOMOC ON)

target_sources(keyswarm_core PRIVATE version.h version.cpp)

foreach(module base geometry sim document importers render audio)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
        add_subdirectory(${module})
    endif()
endforeach()

# `import keyswarm` (core/python): a Python extension module over ks::core, not part of the libraries.
add_subdirectory(python)
