paraview_add_plugin(Monocle
  VERSION            "${PROJECT_VERSION}"
  REQUIRED_ON_SERVER
  MODULES            Monocle::Filters
  MODULE_FILES       "${PROJECT_SOURCE_DIR}/Filters/vtk.module"
  SERVER_MANAGER_XML Monocle.xml
  # ON needs Qt's help tools, which a server-side build does not have.
  XML_DOCUMENTATION  OFF)
