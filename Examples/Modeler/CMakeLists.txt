# monocle-modeler: the main job, headless — a scene file becomes a textured model (glTF, OBJ,
# PLY, VTP) and, on request, a screenshot — and the Modeler window (ModelerWindow.cxx, a static
# library so that the window's hover benchmark drives the same window).
add_library(MonocleModelerWindow STATIC ModelerWindow.cxx ModelerWindowFrame.cxx ModelerWindowKeys.cxx
  ModelerWindowModel.cxx)
target_include_directories(MonocleModelerWindow PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(MonocleModelerWindow PUBLIC
  Monocle::Filters Monocle::Widgets VTK::InteractionWidgets VTK::RenderingFreeType VTK::CommonCore
  VTK::CommonDataModel VTK::CommonExecutionModel VTK::IOImage VTK::RenderingCore
  VTK::RenderingOpenGL2 VTK::InteractionStyle ${CMAKE_DL_LIBS})
monocle_set_warnings(MonocleModelerWindow)

add_executable(monocle-modeler monocle-modeler.cxx)
target_link_libraries(monocle-modeler PRIVATE MonocleModelerWindow
  Monocle::Filters Monocle::Widgets VTK::InteractionWidgets VTK::RenderingFreeType VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::IOImage
  VTK::IOGeometry VTK::IOPLY VTK::IOXML VTK::RenderingCore VTK::RenderingOpenGL2
  VTK::InteractionStyle)
vtk_module_autoinit(TARGETS monocle-modeler MODULES Monocle::Filters Monocle::Widgets
  VTK::IOImage VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle)
monocle_set_warnings(monocle-modeler)
install(TARGETS monocle-modeler RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}" COMPONENT runtime)
set_target_properties(monocle-modeler PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
