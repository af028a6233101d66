# Python tests: always /usr/bin/python3 (the interpreter of the system VTK's vtkmodules).
add_test(NAME Python.Saliency
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestSaliencyPython.py"
          "${MONOCLE_DATA_DIR}/coffee.png")
set_tests_properties(Python.Saliency PROPERTIES
  LABELS "python" TIMEOUT 120 ENVIRONMENT "PYTHONPATH=${MONOCLE_PYTHONPATH}")

# Examples/Python, one per paradigm, run as tests: photo + clicks to an exported model
foreach (example IN ITEMS cylinder_from_clicks symmetric_from_clicks)
  add_test(NAME Python.Example.${example}
    COMMAND "${Python3_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/Examples/Python/${example}.py"
            "${CMAKE_CURRENT_BINARY_DIR}/${example}")
  set_tests_properties(Python.Example.${example} PROPERTIES
    LABELS "python" TIMEOUT 120 ENVIRONMENT "PYTHONPATH=${MONOCLE_PYTHONPATH}")
endforeach ()

add_test(NAME Python.Widget
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestWidgetPython.py"
          "${MONOCLE_DATA_DIR}/coffee.png" "${CMAKE_CURRENT_BINARY_DIR}/widget")
set_tests_properties(Python.Widget PROPERTIES
  LABELS "python" TIMEOUT 120 ENVIRONMENT "PYTHONPATH=${MONOCLE_PYTHONPATH}")

# §4.2 on ETH-80's toy car (research data: read from MONOCLE_SHARED_DATA_DIR, skipped without it)
add_test(NAME Python.Eth80Car
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestEth80Car.py" numbers
          "${PROJECT_SOURCE_DIR}/Testing/Data/eth80-car2-035-045.monocle.json"
          "${MONOCLE_SHARED_DATA_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/eth80-car")
set_tests_properties(Python.Eth80Car PROPERTIES LABELS "python" TIMEOUT 120
  SKIP_RETURN_CODE 77 ENVIRONMENT "PYTHONPATH=${MONOCLE_PYTHONPATH}")
