# Applications built on the MedVis modules, installed to bin/: the command-line renderer, the
# Qt viewer and the browser viewer (medvis-web, Python).
add_subdirectory(medvis-render)
add_subdirectory(medvis-viewer)
add_subdirectory(medvis-web)
