add_executable(keyswarm main.cpp)
target_link_libraries(keyswarm PRIVATE ks::core ks::options)
set_target_properties(keyswarm PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
install(TARGETS keyswarm RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
