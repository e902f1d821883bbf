# Unit tests link core only (QTEST_GUILESS_MAIN); one folder per module.
foreach(module sim geometry importers render document audio)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
        add_subdirectory(${module})
    endif()
endforeach()
