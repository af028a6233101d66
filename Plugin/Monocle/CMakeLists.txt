# The proxies live beside their sections (Filters/<Section>/Monocle<Section>.xml), in the paper's
# order; Python.ParametersAgree checks them against the parameter table.
set(monocle_plugin_xmls)
foreach (section IN ITEMS Saliency Tracing Nurbs Cylinders Symmetry Scene)
  list(APPEND monocle_plugin_xmls "${PROJECT_SOURCE_DIR}/Filters/${section}/Monocle${section}.xml")
endforeach ()
paraview_add_plugin(Monocle
  VERSION            "${PROJECT_VERSION}"
  REQUIRED_ON_SERVER
  MODULES            Monocle::Filters
  MODULE_FILES       "${PROJECT_SOURCE_DIR}/Filters/vtk.module"
  SERVER_MANAGER_XML ${monocle_plugin_xmls}
  # ON needs Qt's help tools, which a server-side build does not have.
  XML_DOCUMENTATION  OFF)
