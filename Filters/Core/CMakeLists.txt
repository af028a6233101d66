# Monocle::Core — the VTK-free algorithm library (C++17, OpenCV, Eigen). Built as a static,
# position-independent library and linked privately into the VTK module, so that each of the two
# builds (system VTK, ParaView's VTK) carries its own copy and nothing in Core sees VTK.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc)
find_package(Threads REQUIRED)
find_package(Eigen3 3.3 REQUIRED CONFIG)
find_package(nlohmann_json 3 REQUIRED)
find_package(CGAL 5 REQUIRED)

set(monocle_core_sources
  EdgeTracer.cxx
  FileIO.cxx
  GeneralizedCylinder.cxx
  Gltf.cxx
  LargeBuffer.cxx
  NurbsCurve.cxx
  NurbsIO.cxx
  Saliency.cxx
  Scene.cxx
  SceneEditor.cxx
  SmoothLocalSymmetry.cxx
  SymmetricSurfaces.cxx
  WorkQueue.cxx)
set(monocle_core_headers
  EdgeTracer.h
  FileIO.h
  GeneralizedCylinder.h
  Gltf.h
  Labels.h
  LargeBuffer.h
  NurbsCurve.h
  NurbsIO.h
  Roots.h
  Saliency.h
  Scene.h
  SceneEditor.h
  SmoothLocalSymmetry.h
  SymmetricSurfaces.h
  WorkQueue.h)

add_library(MonocleCore STATIC ${monocle_core_sources})
add_library(Monocle::Core ALIAS MonocleCore)
set_target_properties(MonocleCore PROPERTIES
  POSITION_INDEPENDENT_CODE ON
  EXPORT_NAME Core)
target_compile_features(MonocleCore PUBLIC cxx_std_17)
target_include_directories(MonocleCore PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>"
  "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/monocle/core>")
# Only the OpenCV components used: opencv_viz would drag the system VTK into the plug-in.
target_link_libraries(MonocleCore PUBLIC opencv_core opencv_imgproc Threads::Threads)
# Eigen and nlohmann-json are header-only and used inside Core's .cxx files only.
target_link_libraries(MonocleCore PRIVATE $<BUILD_INTERFACE:Eigen3::Eigen>
  $<BUILD_INTERFACE:nlohmann_json::nlohmann_json> $<BUILD_INTERFACE:CGAL::CGAL>)
monocle_set_warnings(MonocleCore)

install(TARGETS MonocleCore EXPORT MonocleCoreTargets
  ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}" COMPONENT development)
install(FILES ${monocle_core_headers}
  DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/monocle/core" COMPONENT development)
