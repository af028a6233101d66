# Tests of the VTK filters (system VTK build; no X server needed).
# The sections' filter tests (Filters/<Section>/Testing/) and the ones across sections (here).
set(s "${MONOCLE_SECTIONS_DIR}")
add_executable(MonocleFilterTests
  ${s}/Saliency/Testing/TestSaliencyFilter.cxx
  ${s}/Tracing/Testing/TestEdgeTracerFilter.cxx
  ${s}/Nurbs/Testing/TestNurbsFitFilter.cxx
  ${s}/Cylinders/Testing/TestGeneralizedCylinderFilter.cxx
  ${s}/Symmetry/Testing/TestSymmetricSurfacesFilter.cxx
  ${s}/Camera/Testing/TestPerspectiveFilter.cxx
  ${s}/Scene/Testing/TestSceneFilters.cxx
  ${s}/Scene/Testing/TestSceneReconstructionFilter.cxx
  ${s}/Scene/Testing/TestSceneClicksFilter.cxx
  TestBadInputMatrix.cxx TestPieceRequests.cxx)
target_link_libraries(MonocleFilterTests PRIVATE
  Monocle::Filters VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel
  VTK::IOImage VTK::ImagingCore VTK::ImagingColor VTK::TestingRendering GTest::gtest_main)
target_compile_definitions(MonocleFilterTests PRIVATE "MONOCLE_DATA_DIR=\"${MONOCLE_DATA_DIR}\""
  "MONOCLE_TEST_PHOTOS_DIR=\"${MONOCLE_TEST_PHOTOS_DIR}\""
  "MONOCLE_SHARED_DATA_DIR=\"${MONOCLE_SHARED_DATA_DIR}\""
  "MONOCLE_TEST_OUTPUT_DIR=\"${CMAKE_CURRENT_BINARY_DIR}/Output\""
  "MONOCLE_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
# the tests rebuild curves from the output arrays with Core
target_link_libraries(MonocleFilterTests PRIVATE Monocle::Core)
vtk_module_autoinit(TARGETS MonocleFilterTests MODULES Monocle::Filters VTK::IOImage)
# the perspective truth harness (PerspectiveTruth.h) does its geometry with Eigen
find_package(Eigen3 3.3 REQUIRED CONFIG)
target_link_libraries(MonocleFilterTests PRIVATE Eigen3::Eigen)
monocle_set_warnings(MonocleFilterTests)
gtest_discover_tests(MonocleFilterTests DISCOVERY_TIMEOUT 60 TEST_PREFIX "Filters."
  PROPERTIES LABELS "filters")

# Resource limits: the saliency filter on the largest image it accepts (2^26 pixels) and its peak
# memory against the documented bound (docs/RELIABILITY.md).
add_executable(TestSaliencyMemory ${s}/Saliency/Testing/TestSaliencyMemory.cxx)
target_link_libraries(TestSaliencyMemory PRIVATE Monocle::Filters VTK::CommonCore
  VTK::CommonDataModel VTK::CommonExecutionModel)
vtk_module_autoinit(TARGETS TestSaliencyMemory MODULES Monocle::Filters)
monocle_set_warnings(TestSaliencyMemory)
add_test(NAME Filters.SaliencyMemoryAtThePixelCap COMMAND TestSaliencyMemory)
set_tests_properties(Filters.SaliencyMemoryAtThePixelCap PROPERTIES LABELS "filters" TIMEOUT 600
  RUN_SERIAL ON)
