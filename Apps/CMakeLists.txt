# Command-line applications built on the MedVis modules, installed to bin/.
add_subdirectory(medvis-render)
