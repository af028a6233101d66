add_test(NAME Install.FindPackageConsumer
  COMMAND "${CMAKE_COMMAND}"
          "-DBUILD_DIR=${CMAKE_BINARY_DIR}" "-DSOURCE_DIR=${PROJECT_SOURCE_DIR}"
          "-DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work" "-DPHOTO=${MONOCLE_DATA_DIR}/coffee.png"
          "-DPYTHON=${Python3_EXECUTABLE}" "-DPYTHON_DESTINATION=${MONOCLE_PYTHON_DESTINATION}"
          -P "${CMAKE_CURRENT_SOURCE_DIR}/TestInstall.cmake")
set_tests_properties(Install.FindPackageConsumer PROPERTIES LABELS "install" TIMEOUT 600)
