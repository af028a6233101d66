# Rendering tests (system VTK). They need an X server: run ctest under
#   xvfb-run -a -s "-screen 0 1024x768x24" ctest
# or exclude them with `ctest -LE rendering`.
add_library(MonocleImageComparison STATIC MonocleImageComparison.cxx)
target_include_directories(MonocleImageComparison PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(MonocleImageComparison PUBLIC
  VTK::CommonCore VTK::IOImage VTK::ImagingCore VTK::RenderingCore VTK::TestingRendering)
monocle_set_warnings(MonocleImageComparison)

set(monocle_rendering_tmp "${CMAKE_CURRENT_BINARY_DIR}/Temporary")
file(MAKE_DIRECTORY "${monocle_rendering_tmp}")

# monocle_add_rendering_test(NAME SOURCE): the test NAME against Baseline/NAME.png, and
# NAME.ChangedSceneMustFail with --change --expect-mismatch.
function (monocle_add_rendering_test name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE MonocleImageComparison Monocle::Filters
    VTK::CommonCore VTK::CommonDataModel VTK::IOImage VTK::ImagingCore VTK::ImagingColor
    VTK::RenderingCore VTK::RenderingOpenGL2 VTK::InteractionStyle)
  target_compile_definitions(${name} PRIVATE "MONOCLE_DATA_DIR=\"${MONOCLE_DATA_DIR}\"")
  vtk_module_autoinit(TARGETS ${name}
    MODULES Monocle::Filters VTK::RenderingOpenGL2 VTK::InteractionStyle VTK::RenderingCore)
  monocle_set_warnings(${name})
  set(baseline "${MONOCLE_BASELINE_DIR}/${name}.png")
  add_test(NAME Rendering.${name}
    COMMAND ${name} -V "${baseline}" -T "${monocle_rendering_tmp}")
  add_test(NAME Rendering.${name}.ChangedSceneMustFail
    COMMAND ${name} --change --expect-mismatch -V "${baseline}" -T "${monocle_rendering_tmp}")
  set_tests_properties(Rendering.${name} Rendering.${name}.ChangedSceneMustFail PROPERTIES
    LABELS "rendering" TIMEOUT 120)
endfunction ()

monocle_add_rendering_test(TestSaliencyRender ${MONOCLE_SECTIONS_DIR}/Saliency/Testing/TestSaliencyRender.cxx)
monocle_add_rendering_test(TestEdgeTracerRender ${MONOCLE_SECTIONS_DIR}/Tracing/Testing/TestEdgeTracerRender.cxx)
monocle_add_rendering_test(TestNurbsFitRender ${MONOCLE_SECTIONS_DIR}/Nurbs/Testing/TestNurbsFitRender.cxx)
monocle_add_rendering_test(TestGeneralizedCylinderRender ${MONOCLE_SECTIONS_DIR}/Cylinders/Testing/TestGeneralizedCylinderRender.cxx)

# §4.2 end to end from a rendered image: reports its figures and checks them (no baseline).
add_executable(TestSymmetricEndToEnd ${MONOCLE_SECTIONS_DIR}/Symmetry/Testing/TestSymmetricEndToEnd.cxx)
target_link_libraries(TestSymmetricEndToEnd PRIVATE MonocleImageComparison Monocle::Filters
  Monocle::Core VTK::CommonCore VTK::CommonDataModel VTK::IOImage VTK::RenderingCore
  VTK::RenderingOpenGL2)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc)
target_link_libraries(TestSymmetricEndToEnd PRIVATE opencv_core opencv_imgproc)
vtk_module_autoinit(TARGETS TestSymmetricEndToEnd
  MODULES Monocle::Filters VTK::RenderingOpenGL2 VTK::RenderingCore)
monocle_set_warnings(TestSymmetricEndToEnd)
add_test(NAME Rendering.SymmetricEndToEnd COMMAND TestSymmetricEndToEnd)
set_tests_properties(Rendering.SymmetricEndToEnd PROPERTIES LABELS "rendering" TIMEOUT 120)

add_executable(TestGeneralizedCylinderEndToEnd
  ${MONOCLE_SECTIONS_DIR}/Cylinders/Testing/TestGeneralizedCylinderEndToEnd.cxx)
target_link_libraries(TestGeneralizedCylinderEndToEnd PRIVATE MonocleImageComparison
  Monocle::Filters Monocle::Core VTK::CommonCore VTK::CommonDataModel VTK::IOImage
  VTK::RenderingCore VTK::RenderingOpenGL2 opencv_core opencv_imgproc)
vtk_module_autoinit(TARGETS TestGeneralizedCylinderEndToEnd
  MODULES Monocle::Filters VTK::RenderingOpenGL2 VTK::RenderingCore)
monocle_set_warnings(TestGeneralizedCylinderEndToEnd)
add_test(NAME Rendering.GeneralizedCylinderEndToEnd COMMAND TestGeneralizedCylinderEndToEnd)
set_tests_properties(Rendering.GeneralizedCylinderEndToEnd PROPERTIES LABELS "rendering" TIMEOUT 120)
# the same cylinder softly shaded, 0.05 grey levels off its background (the low-contrast case)
add_test(NAME Rendering.GeneralizedCylinderEndToEndLowContrast
  COMMAND TestGeneralizedCylinderEndToEnd soft)
set_tests_properties(Rendering.GeneralizedCylinderEndToEndLowContrast PROPERTIES
  LABELS "rendering" TIMEOUT 120)

# The main job's screenshots (monocle-modeler --screenshot) against baselines: for each bundled
# scene and view, a fixture renders it, the comparison checks it; the orbit rendering compared with
# the original view's baseline must fail.
add_executable(MonocleCompareImage MonocleCompareImage.cxx)
target_link_libraries(MonocleCompareImage PRIVATE MonocleImageComparison VTK::IOImage)
vtk_module_autoinit(TARGETS MonocleCompareImage MODULES VTK::RenderingOpenGL2 VTK::IOImage)
monocle_set_warnings(MonocleCompareImage)
foreach (example IN ITEMS coffee blox coffee-clicks)
  foreach (view IN ITEMS original orbit)
    set(name Modeler-${example}-${view})
    set(shot "${monocle_rendering_tmp}/${name}-screenshot.png")
    add_test(NAME Rendering.${name}.Screenshot
      COMMAND monocle-modeler "${MONOCLE_DATA_DIR}/${example}.monocle.json"
        --screenshot "${shot}" --view ${view} --quiet)
    set_tests_properties(Rendering.${name}.Screenshot PROPERTIES
      FIXTURES_SETUP ${name} LABELS "rendering" TIMEOUT 120)
    add_test(NAME Rendering.${name}
      COMMAND MonocleCompareImage "${shot}" -V "${MONOCLE_BASELINE_DIR}/${name}.png"
        -T "${monocle_rendering_tmp}")
    set_tests_properties(Rendering.${name} PROPERTIES
      FIXTURES_REQUIRED ${name} LABELS "rendering" TIMEOUT 120)
  endforeach ()
  # the bare shape (--look clay): lit, untextured, no photo behind it
  set(name Modeler-${example}-clay)
  add_test(NAME Rendering.${name}
    COMMAND "${CMAKE_COMMAND}" -DMODELER=$<TARGET_FILE:monocle-modeler>
      -DCOMPARE=$<TARGET_FILE:MonocleCompareImage> -DSCENE=${MONOCLE_DATA_DIR}/${example}.monocle.json
      -DSHOT=${monocle_rendering_tmp}/${name}-screenshot.png -DBASELINE=${MONOCLE_BASELINE_DIR}/${name}.png
      -DTEXTURED=${MONOCLE_BASELINE_DIR}/Modeler-${example}-orbit.png
      -DTEMPORARY=${monocle_rendering_tmp} -P "${CMAKE_CURRENT_SOURCE_DIR}/ClayScreenshot.cmake")
  set_tests_properties(Rendering.${name} PROPERTIES LABELS "rendering" TIMEOUT 120)
  add_test(NAME Rendering.Modeler-${example}.OrbitIsNotOriginal
    COMMAND MonocleCompareImage "${monocle_rendering_tmp}/Modeler-${example}-orbit-screenshot.png"
      --expect-mismatch -V "${MONOCLE_BASELINE_DIR}/Modeler-${example}-original.png"
      -T "${monocle_rendering_tmp}")
  set_tests_properties(Rendering.Modeler-${example}.OrbitIsNotOriginal PROPERTIES
    FIXTURES_REQUIRED "Modeler-${example}-orbit;Modeler-${example}-original" LABELS "rendering")
endforeach ()

# vtkMonocleTraceWidget from a recorded event log (Testing/Data/TraceWidget-coffee.log).
add_executable(TestTraceWidget TestTraceWidget.cxx)
target_link_libraries(TestTraceWidget PRIVATE MonocleImageComparison Monocle::Filters Monocle::Core
  Monocle::Widgets VTK::CommonCore VTK::CommonDataModel VTK::IOImage VTK::ImagingCore
  VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle
  VTK::InteractionWidgets)
target_compile_definitions(TestTraceWidget PRIVATE "MONOCLE_DATA_DIR=\"${MONOCLE_DATA_DIR}\""
  "TEMPORARY_DIR=\"${monocle_rendering_tmp}\"")
vtk_module_autoinit(TARGETS TestTraceWidget MODULES Monocle::Filters Monocle::Widgets
  VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle VTK::RenderingCore)
monocle_set_warnings(TestTraceWidget)
add_test(NAME Rendering.TraceWidget
  COMMAND TestTraceWidget "${CMAKE_SOURCE_DIR}/Testing/Data/TraceWidget-coffee.log"
    -V "${MONOCLE_BASELINE_DIR}/TestTraceWidget.png" -T "${monocle_rendering_tmp}")
# its changed-scene twin: the same events on the photo mirrored left to right must not match
add_test(NAME Rendering.TraceWidget.ChangedSceneMustFail
  COMMAND TestTraceWidget "${CMAKE_SOURCE_DIR}/Testing/Data/TraceWidget-coffee.log" --change
    --expect-mismatch -V "${MONOCLE_BASELINE_DIR}/TestTraceWidget.png" -T "${monocle_rendering_tmp}")
set_tests_properties(Rendering.TraceWidget Rendering.TraceWidget.ChangedSceneMustFail PROPERTIES
  LABELS "rendering" TIMEOUT 120)
