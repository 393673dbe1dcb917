# tests/optimizer/: one folder per optimizer part, each added when it exists.
foreach(part calibration design)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
