# The main job (monocle-modeler) end to end, headless: exports read back by independent readers.
add_test(NAME Modeler.ExportsAndErrors
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestModeler.py"
          "$<TARGET_FILE:monocle-modeler>" "${MONOCLE_DATA_DIR}/coffee.monocle.json"
          "${CMAKE_CURRENT_BINARY_DIR}/Work")
set_tests_properties(Modeler.ExportsAndErrors PROPERTIES LABELS "modeler" TIMEOUT 300)

# The Modeler window (needs an X server: run ctest under xvfb-run).
add_test(NAME Modeler.Window
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestModelerWindow.py"
          "$<TARGET_FILE:monocle-modeler>" "$<TARGET_FILE:MonocleCompareImage>"
          "${MONOCLE_DATA_DIR}" "${CMAKE_SOURCE_DIR}/Testing/Data" "${MONOCLE_BASELINE_DIR}"
          "${CMAKE_CURRENT_BINARY_DIR}/WindowWork")
set_tests_properties(Modeler.Window PROPERTIES LABELS "modeler;rendering" TIMEOUT 600)

# The Modeler window on the X server's screen (real pointer moves, an Expose, a resize) against
# the same session with every frame copied whole; needs xdotool and ImageMagick (skipped without).
add_test(NAME Modeler.WindowScreen
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestModelerWindowScreen.py"
          "$<TARGET_FILE:monocle-modeler>" "${MONOCLE_DATA_DIR}"
          "${CMAKE_CURRENT_BINARY_DIR}/ScreenWork")
# RUN_SERIAL: it finds its window by name and reads the X server's pixels, which another test's
# window (Modeler.Window) running beside it on the same server would disturb.
set_tests_properties(Modeler.WindowScreen PROPERTIES LABELS "modeler;rendering" TIMEOUT 300
  SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
