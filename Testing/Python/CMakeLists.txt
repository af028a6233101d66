# Python tests: always /usr/bin/python3 (the interpreter of the system VTK's vtkmodules).
# The stages from Python, one file per paper section, each in its section's Testing/ folder
# (realphotos.py, the helpers they share, stays here: it is on their PYTHONPATH).
set(python_stage_Saliency "${MONOCLE_SECTIONS_DIR}/Saliency/Testing")
set(python_stage_Tracing "${MONOCLE_SECTIONS_DIR}/Tracing/Testing")
set(python_stage_Cylinder "${MONOCLE_SECTIONS_DIR}/Cylinders/Testing")
set(python_stage_Symmetry "${MONOCLE_SECTIONS_DIR}/Symmetry/Testing")
set(python_stage_Package "${CMAKE_CURRENT_SOURCE_DIR}")
foreach (stage IN ITEMS Saliency Tracing Cylinder Symmetry Package)
  add_test(NAME Python.${stage}
    COMMAND "${Python3_EXECUTABLE}" "${python_stage_${stage}}/Test${stage}Python.py"
            "${MONOCLE_DATA_DIR}/coffee.png")
  set_tests_properties(Python.${stage} PROPERTIES LABELS "python" TIMEOUT 120
    ENVIRONMENT "PYTHONPATH=${MONOCLE_PYTHONPATH}:${CMAKE_CURRENT_SOURCE_DIR}")
endforeach ()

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
# the same widget through a real interactor (events, not method calls): needs X
add_test(NAME Python.WidgetInteractor
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestWidgetPython.py"
          "${MONOCLE_DATA_DIR}/coffee.png" "${CMAKE_CURRENT_BINARY_DIR}/widget-interactor"
          --interactor)
set_tests_properties(Python.WidgetInteractor PROPERTIES
  LABELS "python;rendering" TIMEOUT 120 ENVIRONMENT "PYTHONPATH=${MONOCLE_PYTHONPATH}")

# §4.2 on real photos of research sets (read from MONOCLE_SHARED_DATA_DIR, skipped without it;
# the environment variable of that name, when set, overrides the path passed here):
# ETH-80's toy car and BSDS500's château. Python.NAME checks the numbers; Rendering.NAME (needs
# X) the renderings against the photo, its mask and each other. The sets may not be
# redistributed: the scenes are made at test time (MakeNAMEScene.py), nothing is committed.
foreach (name IN LISTS MONOCLE_REAL_PHOTO_CASES)
  add_test(NAME Python.${name}
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Test${name}.py" numbers
            "${MONOCLE_SHARED_DATA_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/${name}-numbers")
  add_test(NAME Rendering.${name}
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Test${name}.py" render
            "${MONOCLE_SHARED_DATA_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/${name}-render"
            "$<TARGET_FILE:monocle-modeler>" "$<TARGET_FILE:MonocleCompareImage>")
  set_tests_properties(Python.${name} PROPERTIES LABELS "python")
  set_tests_properties(Rendering.${name} PROPERTIES LABELS "rendering")
  set_tests_properties(Python.${name} Rendering.${name} PROPERTIES TIMEOUT 120
    SKIP_RETURN_CODE 77 ENVIRONMENT "PYTHONPATH=${MONOCLE_PYTHONPATH}")
endforeach ()

# Each parameter written once (Filters/Core/Parameters.h): the VTK filters, the plug-in XML, the
# scene file and docs/PARAMETERS.md against the table.
add_test(NAME Python.ParametersAgree
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestParameters.py"
          "${PROJECT_SOURCE_DIR}/Filters" "${PROJECT_SOURCE_DIR}/docs/PARAMETERS.md"
          "${PROJECT_SOURCE_DIR}/docs/FILTERS.md" "${MONOCLE_DATA_DIR}/coffee.png" "${CMAKE_CURRENT_BINARY_DIR}/parameters")
set_tests_properties(Python.ParametersAgree PROPERTIES
  LABELS "python" TIMEOUT 120 ENVIRONMENT "PYTHONPATH=${MONOCLE_PYTHONPATH}")
