# The committed networks in maps/ are what maps/build_maps.sh makes of the committed sources.
# -DMAPS=<source maps dir> -DWORK=<scratch dir>
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
execute_process(COMMAND sh ${MAPS}/build_maps.sh ${WORK} RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "build_maps.sh failed (${rc}): ${err}")
endif()
foreach(net street street_righthand village grid acosta acosta_lefthand braunschweig braunschweig_lefthand)
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${MAPS}/${net}.net.xml ${WORK}/${net}.net.xml
                  RESULT_VARIABLE diff)
  if(NOT diff EQUAL 0)
    message(FATAL_ERROR "maps/${net}.net.xml is not current: run maps/build_maps.sh and commit the result")
  endif()
endforeach()
