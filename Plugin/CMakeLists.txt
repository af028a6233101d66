# The ParaView plug-in `Monocle`: the Monocle::Filters module built once more against
# ParaView 5.11's bundled VTK, with server-manager XML for the GUI, pvpython and pvserver.
paraview_plugin_scan(
  PLUGIN_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/Monocle/paraview.plugin"
  PROVIDES_PLUGINS  monocle_plugins
  ENABLE_BY_DEFAULT ON
  HIDE_PLUGINS_FROM_CACHE ON)
paraview_plugin_build(
  PLUGINS              ${monocle_plugins}
  RUNTIME_DESTINATION  "${CMAKE_INSTALL_BINDIR}"
  LIBRARY_DESTINATION  "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_SUBDIRECTORY "${PARAVIEW_PLUGIN_SUBDIR}"
  PLUGINS_FILE_NAME    "monocle.plugins.xml"
  TARGET               monocle_paraview_plugins)

if (BUILD_TESTING)
  add_subdirectory("${PROJECT_SOURCE_DIR}/Testing/Plugin" "${CMAKE_BINARY_DIR}/Testing/Plugin")
endif ()
