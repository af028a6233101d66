# Monocle::Widgets — vtkMonocleTraceWidget and its representation (issue: the interactive widget).
# Built with the system VTK only (the ParaView plug-in has no use for a render-window widget).
vtk_module_add_module(Monocle::Widgets
  CLASSES vtkMonocleTraceRepresentation vtkMonocleTraceWidget
  # the representation's other sources (see vtkMonocleTraceRepresentationInternals.h)
  SOURCES vtkMonocleTraceRepresentationDrawing.cxx vtkMonocleTraceRepresentationHistory.cxx
          vtkMonocleTraceRepresentationTracing.cxx
  PRIVATE_HEADERS vtkMonocleTraceRepresentationInternals.h)
vtk_module_link(Monocle::Widgets PRIVATE $<BUILD_INTERFACE:Monocle::Core>)
monocle_module_warnings(Monocle::Widgets)
