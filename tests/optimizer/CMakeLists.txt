# Tests of the optimizer's parts, one folder each (added when it exists).
foreach(part distributed calibration design)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
