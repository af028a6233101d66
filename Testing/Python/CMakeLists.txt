# Python tests: always /usr/bin/python3 (the interpreter of the system VTK's vtkmodules).
add_test(NAME Python.Saliency
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestSaliencyPython.py"
          "${MONOCLE_DATA_DIR}/coffee.png")
set_tests_properties(Python.Saliency PROPERTIES
  LABELS "python" TIMEOUT 120 ENVIRONMENT "PYTHONPATH=${MONOCLE_PYTHONPATH}")
