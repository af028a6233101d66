# Monocle::Filters — thin VTK filters over Monocle::Core. The same file is built against the
# system VTK 9.1 and against ParaView 5.11's VTK 9.2 (the plug-in).
set(classes
  vtkMonocleEdgeTracer
  vtkMonocleGeneralizedCylinder
  vtkMonocleGLTFWriter
  vtkMonocleModelWriter
  vtkMonocleNurbsFit
  vtkMonocleNurbsReader
  vtkMonocleNurbsWriter
  vtkMonocleParameters
  vtkMonocleSaliency
  vtkMonocleSceneClicks
  vtkMonocleSceneCurves
  vtkMonocleSceneReader
  vtkMonocleSceneReconstruction
  vtkMonocleSceneWriter
  vtkMonocleSymmetricSurfaces)

vtk_module_add_module(Monocle::Filters
  CLASSES ${classes}
  SOURCES MonocleFilterCamera.cxx MonocleFilterParameters.cxx MonocleNurbsPolyData.cxx
  PRIVATE_HEADERS MonocleFilterCamera.h MonocleFilterParameters.h MonocleNurbsPolyData.h)

# Core is static and private: consumers of the module never see OpenCV or Core.
vtk_module_link(Monocle::Filters PRIVATE $<BUILD_INTERFACE:Monocle::Core>)
monocle_module_warnings(Monocle::Filters)
