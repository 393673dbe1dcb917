# `tbm sweep` of a small CFM + coarse-DEM grid alone and under `mpirun -np 2`: the
# same table (stdout), the same sweep.csv, the same cache entries — bit for bit.
# The scene is a 100 mm disc on a small block so that each cut takes seconds.
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
file(WRITE ${WORK}/small-disc.toml "name = \"100 mm test disc\"\nsource = \"test\"\ndiameter_mm = 100\n"
     "tip_width_mm = 10\ntip_fillet_radius_mm = 2\nflank_half_angle_deg = 20\nrated_load_kN = 100\n"
     "max_rim_speed_m_min = 165\n")
set(args sweep --cutter ${WORK}/small-disc.toml --fidelity dem-coarse --spacings-mm 30,40,50 --penetrations-mm 4
    --speed-m-s 10 --steady-mm 30 --side-margin-mm 20 --depth-margin-mm 30 --threads 2)
execute_process(COMMAND ${TBM} ${args} --out ${WORK}/serial OUTPUT_VARIABLE serial RESULT_VARIABLE serial_rc
                ERROR_VARIABLE serial_err WORKING_DIRECTORY ${SOURCE_DIR})
separate_arguments(flags UNIX_COMMAND "${MPIRUN_FLAGS}")
execute_process(COMMAND ${MPIRUN} ${flags} -np 2 ${TBM} ${args} --out ${WORK}/ranks OUTPUT_VARIABLE ranks
                RESULT_VARIABLE ranks_rc ERROR_VARIABLE ranks_err WORKING_DIRECTORY ${SOURCE_DIR})
if(NOT serial_rc EQUAL 0 OR NOT ranks_rc EQUAL 0)
  message(FATAL_ERROR "tbm sweep failed: alone ${serial_rc} (${serial_err}), mpirun ${ranks_rc} (${ranks_err})")
endif()
if(NOT serial STREQUAL ranks)
  message(FATAL_ERROR "the 2-rank table differs:\n${serial}\n---\n${ranks}")
endif()
file(READ ${WORK}/serial/sweep.csv serial_csv)
file(READ ${WORK}/ranks/sweep.csv ranks_csv)
if(NOT serial_csv STREQUAL ranks_csv)
  message(FATAL_ERROR "sweep.csv differs:\n${serial_csv}\n---\n${ranks_csv}")
endif()
file(GLOB entries RELATIVE ${WORK}/serial/cache ${WORK}/serial/cache/*.forces.csv)
list(LENGTH entries n)
if(NOT n EQUAL 3)
  message(FATAL_ERROR "expected 3 DEM cuts in the cache, found ${n}")
endif()
foreach(e ${entries})
  file(READ ${WORK}/serial/cache/${e} a)
  if(NOT EXISTS ${WORK}/ranks/cache/${e})
    message(FATAL_ERROR "rank 0 did not write the cache entry ${e}")
  endif()
  file(READ ${WORK}/ranks/cache/${e} b)
  if(NOT a STREQUAL b)
    message(FATAL_ERROR "force history ${e} differs between 1 and 2 ranks")
  endif()
endforeach()
# A rerun under mpirun reads every cut from the cache: nothing is simulated.
execute_process(COMMAND ${MPIRUN} ${flags} -np 2 ${TBM} ${args} --out ${WORK}/ranks OUTPUT_VARIABLE again
                RESULT_VARIABLE again_rc ERROR_VARIABLE again_err WORKING_DIRECTORY ${SOURCE_DIR})
if(NOT again_rc EQUAL 0 OR NOT again STREQUAL serial OR again_err MATCHES "DEM cut [0-9]+/[0-9]+ done")
  message(FATAL_ERROR "the cached rerun simulated again or differs (${again_rc}):\n${again_err}")
endif()
file(REMOVE_RECURSE ${WORK})
message(STATUS "3 DEM cuts + CFM: 2 ranks equal 1 process bitwise; the rerun read the cache")
