# Tests of the ParaView plug-in (ParaView build). pvbatch is a real copy inside the SDK prefix,
# so it finds ParaView's own Python (see Utilities/paraview-sdk.sh).
set(monocle_pvbatch "${ParaView_PREFIX_PATH}/bin/pvbatch")
if (NOT EXISTS "${monocle_pvbatch}")
  set(monocle_pvbatch "$<TARGET_FILE:ParaView::pvbatch>")
endif ()
add_test(NAME Plugin.Saliency.pvbatch
  COMMAND "${monocle_pvbatch}" --force-offscreen-rendering
          "${CMAKE_CURRENT_SOURCE_DIR}/TestPluginSaliency.py"
          "$<TARGET_FILE:Monocle>" "${MONOCLE_DATA_DIR}/coffee.png")
add_test(NAME Plugin.EdgeTracer.pvbatch
  COMMAND "${monocle_pvbatch}" --force-offscreen-rendering
          "${CMAKE_CURRENT_SOURCE_DIR}/TestPluginEdgeTracer.py"
          "$<TARGET_FILE:Monocle>" "${MONOCLE_DATA_DIR}/coffee.png")
add_test(NAME Plugin.NurbsFit.pvbatch
  COMMAND "${monocle_pvbatch}" --force-offscreen-rendering
          "${CMAKE_CURRENT_SOURCE_DIR}/TestPluginNurbsFit.py"
          "$<TARGET_FILE:Monocle>" "${MONOCLE_DATA_DIR}/coffee.png"
          "${CMAKE_CURRENT_BINARY_DIR}/Output")
add_test(NAME Plugin.GeneralizedCylinder.pvbatch
  COMMAND "${monocle_pvbatch}" --force-offscreen-rendering
          "${CMAKE_CURRENT_SOURCE_DIR}/TestPluginGeneralizedCylinder.py"
          "$<TARGET_FILE:Monocle>" "${MONOCLE_DATA_DIR}/coffee.png")
add_test(NAME Plugin.SymmetricSurfaces.pvbatch
  COMMAND "${monocle_pvbatch}" --force-offscreen-rendering
          "${CMAKE_CURRENT_SOURCE_DIR}/TestPluginSymmetricSurfaces.py"
          "$<TARGET_FILE:Monocle>" "${MONOCLE_DATA_DIR}/blox.monocle.json")
add_test(NAME Plugin.SceneModel.pvbatch
  COMMAND "${monocle_pvbatch}" --force-offscreen-rendering
          "${CMAKE_CURRENT_SOURCE_DIR}/TestPluginSceneModel.py"
          "$<TARGET_FILE:Monocle>" "${MONOCLE_DATA_DIR}/coffee.monocle.json"
          "${MONOCLE_BASELINE_DIR}/ParaView-coffee.png" "${CMAKE_CURRENT_BINARY_DIR}/ParaView-coffee.png")
set(monocle_pvpython "${ParaView_PREFIX_PATH}/bin/pvpython")
set(monocle_pvserver "${ParaView_PREFIX_PATH}/bin/pvserver")
if (NOT EXISTS "${monocle_pvserver}")
  set(monocle_pvserver "$<TARGET_FILE:ParaView::pvserver>")
endif ()
add_test(NAME Plugin.Remote.pvserver
  COMMAND "${monocle_pvpython}" --force-offscreen-rendering
          "${CMAKE_CURRENT_SOURCE_DIR}/TestPluginRemote.py" "${monocle_pvserver}"
          "$<TARGET_FILE:Monocle>" "${MONOCLE_DATA_DIR}/blox.monocle.json")
# The scripts assert; ctest uses their exit code (no PASS_REGULAR_EXPRESSION, which would
# ignore it).
set_tests_properties(Plugin.Saliency.pvbatch Plugin.EdgeTracer.pvbatch Plugin.NurbsFit.pvbatch
  Plugin.GeneralizedCylinder.pvbatch Plugin.SymmetricSurfaces.pvbatch Plugin.SceneModel.pvbatch
  Plugin.Remote.pvserver
  PROPERTIES
  TIMEOUT 300 LABELS "plugin"
  ENVIRONMENT "PYTHONPATH=${ParaView_PREFIX_PATH}/${PARAVIEW_PYTHONPATH}")
