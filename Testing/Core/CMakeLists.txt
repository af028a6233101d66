# GoogleTest of the VTK-free Core (no X, fast).
# The tests are the sections' own (Filters/<Section>/Testing/); this folder keeps what they share.
set(s "${MONOCLE_SECTIONS_DIR}")
add_executable(MonocleCoreTests
  ${s}/Saliency/Testing/TestSaliency.cxx
  ${s}/Saliency/Testing/TestSaliencyImplementation.cxx
  ${s}/Tracing/Testing/TestEdgeTracer.cxx
  ${s}/Tracing/Testing/TestEdgeTracerPhotos.cxx
  ${s}/Nurbs/Testing/TestNurbsCurve.cxx
  ${s}/Nurbs/Testing/TestNurbsCurveRobustness.cxx
  ${s}/Cylinders/Testing/TestSmoothLocalSymmetry.cxx
  ${s}/Cylinders/Testing/TestGeneralizedCylinder.cxx
  ${s}/Cylinders/Testing/TestGeneralizedCylinderPhotos.cxx
  ${s}/Cylinders/Testing/TestGeneralizedCylinderOblique.cxx
  ${s}/Symmetry/Testing/TestSymmetricSurfaces.cxx
  ${s}/Symmetry/Testing/TestSymmetricSurfacesClosed.cxx
  ${s}/Symmetry/Testing/TestPerspectiveSymmetry.cxx
  ${s}/Camera/Testing/TestCamera.cxx
  ${s}/Camera/Testing/TestPerspective.cxx
  ${s}/Scene/Testing/TestScene.cxx
  ${s}/Scene/Testing/TestSceneMalformed.cxx
  ${s}/Scene/Testing/TestSceneEditor.cxx
  ${s}/Export/Testing/TestGltf.cxx)
target_link_libraries(MonocleCoreTests PRIVATE Monocle::Core GTest::gtest_main)
target_compile_definitions(MonocleCoreTests PRIVATE
  "MONOCLE_DATA_DIR=\"${MONOCLE_DATA_DIR}\""
  "MONOCLE_TEST_PHOTOS_DIR=\"${MONOCLE_TEST_PHOTOS_DIR}\""
  "MONOCLE_SHARED_DATA_DIR=\"${MONOCLE_SHARED_DATA_DIR}\"")
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)
target_link_libraries(MonocleCoreTests PRIVATE opencv_imgcodecs)
# the perspective truth harness (PerspectiveTruth.h) does its geometry with Eigen
find_package(Eigen3 3.3 REQUIRED CONFIG)
target_link_libraries(MonocleCoreTests PRIVATE Eigen3::Eigen)
monocle_set_warnings(MonocleCoreTests)
gtest_discover_tests(MonocleCoreTests DISCOVERY_TIMEOUT 60 TEST_PREFIX "Core."
  PROPERTIES LABELS "core")
