# The main job (monocle-modeler) end to end, headless: exports read back by independent readers.
add_test(NAME Modeler.ExportsAndErrors
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestModeler.py"
          "$<TARGET_FILE:monocle-modeler>" "${MONOCLE_DATA_DIR}/coffee.monocle.json"
          "${CMAKE_CURRENT_BINARY_DIR}/Work")
set_tests_properties(Modeler.ExportsAndErrors PROPERTIES LABELS "modeler" TIMEOUT 300)
