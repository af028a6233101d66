# monocle-saliency: the main job of the README for now — the §2.1 saliency maps of a photo.
add_executable(monocle-saliency monocle-saliency.cxx)
target_link_libraries(monocle-saliency PRIVATE
  Monocle::Filters VTK::CommonCore VTK::CommonDataModel VTK::IOImage VTK::ImagingCore)
vtk_module_autoinit(TARGETS monocle-saliency MODULES Monocle::Filters VTK::IOImage)
monocle_set_warnings(monocle-saliency)
install(TARGETS monocle-saliency RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}" COMPONENT runtime)
# Installed next to lib/: find libMonocleFilters relative to the executable.
set_target_properties(monocle-saliency PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
