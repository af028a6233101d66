# Monocle::Filters — thin VTK filters over Monocle::Core. The same file is built against the
# system VTK 9.1 and against ParaView 5.11's VTK 9.2 (the plug-in).
#
# One folder per paper section (docs/ARCHITECTURE.md): Filters/<Section>/ holds the section's VTK
# classes, its Core/ (VTK-free, built into Monocle::Core by Filters/Core/CMakeLists.txt) and its
# Testing/. This folder holds what every filter shares (the parameter copy VTK -> Core, the NURBS
# arrays and port information, serial pieces, the parameter table's VTK face).
set(monocle_filter_sections Saliency Tracing Nurbs Cylinders Symmetry Camera Scene Export)
set(classes
  Tracing/vtkMonocleEdgeTracer
  Cylinders/vtkMonocleGeneralizedCylinder
  Export/vtkMonocleGLTFWriter
  Export/vtkMonocleModelWriter
  Nurbs/vtkMonocleNurbsFit
  Nurbs/vtkMonocleNurbsReader
  Nurbs/vtkMonocleNurbsWriter
  vtkMonocleParameters
  Saliency/vtkMonocleSaliency
  Scene/vtkMonocleSceneClicks
  Scene/vtkMonocleSceneCurves
  Scene/vtkMonocleSceneReader
  Scene/vtkMonocleSceneReconstruction
  Scene/vtkMonocleSceneWriter
  Symmetry/vtkMonocleSymmetricSurfaces)

vtk_module_add_module(Monocle::Filters
  CLASSES ${classes}
  SOURCES Camera/MonocleFilterCamera.cxx MonocleFilterParameters.cxx MonocleNurbsPolyData.cxx
    Scene/vtkMonocleSceneReaderConfigure.cxx Scene/vtkMonocleSceneReconstructionPartial.cxx
  PRIVATE_HEADERS Camera/MonocleFilterCamera.h MonocleFilterParameters.h MonocleNurbsPolyData.h
    Cylinders/MonocleCylinderMesh.h Scene/vtkMonocleSceneReaderInternals.h
    Scene/vtkMonocleSceneReconstructionInternals.h
    Symmetry/MonocleSymmetricOutputs.h
    MonocleSerialPieces.h)
# the sections' headers, found by their names alone as in one flat folder (installed flat)
foreach (section IN LISTS monocle_filter_sections)
  vtk_module_include(Monocle::Filters PUBLIC
    "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/${section}>")
endforeach ()

# Core is static and private: consumers of the module never see OpenCV or Core.
vtk_module_link(Monocle::Filters PRIVATE $<BUILD_INTERFACE:Monocle::Core>)
monocle_module_warnings(Monocle::Filters)
