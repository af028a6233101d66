add_subdirectory(Saliency)
add_subdirectory(Modeler)
