# Generates the three tracker sequences once: cmake -DTOOL=<vs-make-sequence> -DOUT=<dir> -P this.
foreach(object box nonconvex box_cylinder)
  execute_process(COMMAND ${TOOL} ${OUT}/${object} --object ${object} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "vs-make-sequence --object ${object} failed: ${rc}")
  endif()
endforeach()
