# optimizer/: the searches that sit on top of the engine and the models.
#   calibration/  Ceres fits DEM micro-parameters to a rock's lab data (tbmdem::calibration)
#   design/       objectives, the evaluation cache, sweeps and the NLopt design search (tbmdem::design)
#   distributed/  independent evaluations spread over MPI ranks (tbmdem::distributed)
#   studies/      fidelity tables: the cut's and the lab's speed against accuracy (tbmdem::studies)
# Each part is its own library with its own CMakeLists.txt.
foreach(part distributed studies calibration design)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
