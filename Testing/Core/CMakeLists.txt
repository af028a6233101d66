# GoogleTest of the VTK-free Core (no X, fast).
add_executable(MonocleCoreTests TestSaliency.cxx TestEdgeTracer.cxx TestNurbsCurve.cxx
  TestSmoothLocalSymmetry.cxx TestGeneralizedCylinder.cxx TestScene.cxx
  TestSymmetricSurfaces.cxx TestSceneEditor.cxx TestCamera.cxx TestPerspective.cxx
  TestPerspectiveSymmetry.cxx TestGltf.cxx)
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
