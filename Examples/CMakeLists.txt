add_subdirectory(Saliency)
