# monocle-modeler SCENE --screenshot SHOT --view orbit --look clay, then SHOT against BASELINE
# (and it must differ from TEXTURED, the textured orbit baseline).
execute_process(COMMAND "${MODELER}" "${SCENE}" --screenshot "${SHOT}" --view orbit --look clay
  --quiet RESULT_VARIABLE code)
if (NOT code EQUAL 0)
  message(FATAL_ERROR "monocle-modeler --look clay failed (${code})")
endif ()
execute_process(COMMAND "${COMPARE}" "${SHOT}" -V "${BASELINE}" -T "${TEMPORARY}"
  RESULT_VARIABLE code)
if (NOT code EQUAL 0)
  message(FATAL_ERROR "the clay screenshot differs from ${BASELINE}")
endif ()
# the comparison can fail: the textured rendering of the same view is not the clay one
execute_process(COMMAND "${COMPARE}" "${SHOT}" --expect-mismatch -V "${TEXTURED}" -T "${TEMPORARY}"
  RESULT_VARIABLE code)
if (NOT code EQUAL 0)
  message(FATAL_ERROR "the clay screenshot matches the textured baseline ${TEXTURED}")
endif ()
