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
add_test(NAME Plugin.SceneModel.ChangedSceneMustFail.pvbatch
  COMMAND "${monocle_pvbatch}" --force-offscreen-rendering
          "${CMAKE_CURRENT_SOURCE_DIR}/TestPluginSceneModel.py"
          "$<TARGET_FILE:Monocle>" "${MONOCLE_DATA_DIR}/coffee.monocle.json"
          "${MONOCLE_BASELINE_DIR}/ParaView-coffee.png"
          "${CMAKE_CURRENT_BINARY_DIR}/ParaView-coffee-changed.png" --changed-scene)
set(monocle_pvpython "${ParaView_PREFIX_PATH}/bin/pvpython")
set(monocle_pvserver "${ParaView_PREFIX_PATH}/bin/pvserver")
if (NOT EXISTS "${monocle_pvserver}")
  set(monocle_pvserver "$<TARGET_FILE:ParaView::pvserver>")
endif ()
add_test(NAME Plugin.Remote.pvserver
  COMMAND "${monocle_pvpython}" --force-offscreen-rendering
          "${CMAKE_CURRENT_SOURCE_DIR}/TestPluginRemote.py" "${monocle_pvserver}"
          "$<TARGET_FILE:Monocle>" "${MONOCLE_DATA_DIR}/blox.monocle.json")
# The launchers of Utilities/pvpython.sh and pvbatch.sh (ParaView's Python on Debian 12): the SDK
# they run is the one this build uses.
get_filename_component(monocle_pvsdk "${ParaView_PREFIX_PATH}" DIRECTORY)
set(monocle_launcher_env "MONOCLE_PARAVIEW_SDK=${monocle_pvsdk}")
add_test(NAME Plugin.PhotoFrame.pvbatch.sh
  COMMAND bash "${PROJECT_SOURCE_DIR}/Utilities/pvbatch.sh" --force-offscreen-rendering
          "${CMAKE_CURRENT_SOURCE_DIR}/TestPluginPhotoFrame.py"
          "$<TARGET_FILE:Monocle>" "${MONOCLE_DATA_DIR}/coffee.png" "${monocle_pvsdk}")
add_test(NAME Plugin.ObjWriter.pvbatch
  COMMAND "${monocle_pvbatch}" --force-offscreen-rendering
          "${CMAKE_CURRENT_SOURCE_DIR}/TestPluginObjWriter.py"
          "$<TARGET_FILE:Monocle>" "${MONOCLE_DATA_DIR}/coffee.monocle.json"
          "${MONOCLE_DATA_DIR}/coffee.png" "${CMAKE_CURRENT_BINARY_DIR}/Output")
# the GUI's Python Shell, through Utilities/paraview.sh
set(monocle_gui_out "${CMAKE_CURRENT_BINARY_DIR}/Output/gui-python.txt")
add_test(NAME Plugin.GuiPython.paraview.sh
  COMMAND sh -c "rm -f \"$2\" && bash \"$0\" --script=\"$1\" --exit && grep -q \"/paraview/__init__.py Saliency\" \"$2\" && cat \"$2\""
          "${PROJECT_SOURCE_DIR}/Utilities/paraview.sh"
          "${CMAKE_CURRENT_SOURCE_DIR}/TestPluginGuiPython.py" "${monocle_gui_out}")
file(MAKE_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/Output")
set_tests_properties(Plugin.GuiPython.paraview.sh PROPERTIES LABELS "plugin" TIMEOUT 300
  ENVIRONMENT "${monocle_launcher_env};MONOCLE_GUI_PLUGIN=$<TARGET_FILE:Monocle>;MONOCLE_GUI_OUT=${monocle_gui_out}")
# the GUI itself: recorded events drag and Alt+Click seeds with the Monocle Clicks widget, group
# and label them in the panel, press Apply and save the scene (File > Save Data); the setup
# script traces the clicks when Apply sets them, then pvpython reloads the saved scene (--dr: no
# welcome dialog, which would wait for a click)
set(monocle_clicks_out "${CMAKE_CURRENT_BINARY_DIR}/Output/gui-clicks.txt")
set(monocle_clicks_scene "${CMAKE_CURRENT_BINARY_DIR}/Output/gui-clicks.monocle.json")
add_test(NAME Plugin.ClicksGui.paraview.sh
  COMMAND sh -c "rm -f \"$3\" \"$4\" && bash \"$0\" --dr --script=\"$1\" --test-script=\"$2\" --test-directory=\"$5\" --data-directory=\"$6\" --exit && cat \"$3\" && grep -q \"CLICKS GUI OK\" \"$3\" && bash \"$9\" \"$7\" \"$8\" \"$4\""
          "${PROJECT_SOURCE_DIR}/Utilities/paraview.sh"
          "${CMAKE_CURRENT_SOURCE_DIR}/TestPluginClicksGui.py"
          "${CMAKE_CURRENT_SOURCE_DIR}/TestPluginClicksGui.xml" "${monocle_clicks_out}"
          "${monocle_clicks_scene}" "${CMAKE_CURRENT_BINARY_DIR}/Output" "${MONOCLE_DATA_DIR}"
          "${CMAKE_CURRENT_SOURCE_DIR}/TestPluginClicksGuiScene.py" "$<TARGET_FILE:Monocle>"
          "${PROJECT_SOURCE_DIR}/Utilities/pvpython.sh")
set_tests_properties(Plugin.ClicksGui.paraview.sh PROPERTIES LABELS "plugin" TIMEOUT 300
  ENVIRONMENT "${monocle_launcher_env};MONOCLE_GUI_PLUGIN=$<TARGET_FILE:Monocle>;MONOCLE_GUI_OUT=${monocle_clicks_out};MONOCLE_GUI_PHOTO=${MONOCLE_DATA_DIR}/coffee.png")
# the Edge Tracer's own Seed Clicks: recorded events put a click down with the table's +, drag
# it and Alt+Click another with ParaView's poly-line widget, give them CurveIds and Apply; the
# setup script traces them and checks each gives an edge through it
set(monocle_seedclicks_out "${CMAKE_CURRENT_BINARY_DIR}/Output/gui-seed-clicks.txt")
add_test(NAME Plugin.SeedClicksGui.paraview.sh
  COMMAND sh -c "rm -f \"$3\" && bash \"$0\" --dr --script=\"$1\" --test-script=\"$2\" --exit && cat \"$3\" && grep -q \"SEED CLICKS GUI OK\" \"$3\""
          "${PROJECT_SOURCE_DIR}/Utilities/paraview.sh"
          "${CMAKE_CURRENT_SOURCE_DIR}/TestPluginSeedClicksGui.py"
          "${CMAKE_CURRENT_SOURCE_DIR}/TestPluginSeedClicksGui.xml" "${monocle_seedclicks_out}")
set_tests_properties(Plugin.SeedClicksGui.paraview.sh PROPERTIES LABELS "plugin" TIMEOUT 300
  ENVIRONMENT "${monocle_launcher_env};MONOCLE_GUI_PLUGIN=$<TARGET_FILE:Monocle>;MONOCLE_GUI_OUT=${monocle_seedclicks_out};MONOCLE_GUI_PHOTO=${MONOCLE_DATA_DIR}/coffee.png")
# 1, 2 and 4 MPI ranks (mpirun from openmpi-bin, Utilities/setup-debian.sh), through the launcher
find_program(MONOCLE_MPIEXEC NAMES mpirun mpiexec)
if (NOT MONOCLE_MPIEXEC)
  message(FATAL_ERROR "mpirun not found: install openmpi-bin (Utilities/setup-debian.sh)")
endif ()
add_test(NAME Plugin.Parallel.mpirun
  COMMAND bash "${PROJECT_SOURCE_DIR}/Utilities/pvpython.sh" --force-offscreen-rendering
          "${CMAKE_CURRENT_SOURCE_DIR}/TestPluginParallel.py" "${MONOCLE_MPIEXEC}"
          "${monocle_pvserver}" "$<TARGET_FILE:Monocle>" "${MONOCLE_DATA_DIR}/coffee.png"
          "${MONOCLE_DATA_DIR}/coffee.monocle.json")
# seeds placed and moved by mouse events through ParaView's poly-line widget (Monocle Clicks),
# traced, labelled and saved as a scene (a render view with an interactor: pvpython under xvfb)
add_test(NAME Plugin.Clicks.pvpython
  COMMAND "${monocle_pvpython}" "${CMAKE_CURRENT_SOURCE_DIR}/TestPluginClicks.py"
          "$<TARGET_FILE:Monocle>" "${MONOCLE_DATA_DIR}/coffee.png"
          "${CMAKE_CURRENT_BINARY_DIR}/Output")
set_tests_properties(Plugin.Clicks.pvpython PROPERTIES TIMEOUT 300 LABELS "plugin"
  ENVIRONMENT "PYTHONPATH=${ParaView_PREFIX_PATH}/${PARAVIEW_PYTHONPATH}")
set_tests_properties(Plugin.PhotoFrame.pvbatch.sh Plugin.ObjWriter.pvbatch Plugin.Parallel.mpirun
  PROPERTIES LABELS "plugin" ENVIRONMENT "${monocle_launcher_env}")
set_tests_properties(Plugin.PhotoFrame.pvbatch.sh Plugin.ObjWriter.pvbatch PROPERTIES TIMEOUT 300)
set_tests_properties(Plugin.Parallel.mpirun PROPERTIES TIMEOUT 1200 RUN_SERIAL ON)
# The scripts assert; ctest uses their exit code (no PASS_REGULAR_EXPRESSION, which would
# ignore it).
set_tests_properties(Plugin.Saliency.pvbatch Plugin.EdgeTracer.pvbatch Plugin.NurbsFit.pvbatch
  Plugin.GeneralizedCylinder.pvbatch Plugin.SymmetricSurfaces.pvbatch Plugin.SceneModel.pvbatch
  Plugin.SceneModel.ChangedSceneMustFail.pvbatch
  Plugin.Remote.pvserver
  PROPERTIES
  TIMEOUT 300 LABELS "plugin"
  ENVIRONMENT "PYTHONPATH=${ParaView_PREFIX_PATH}/${PARAVIEW_PYTHONPATH}")
