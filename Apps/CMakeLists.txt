# Applications built on the MedVis modules. Each is optional in principle, built by default.
add_subdirectory(medvis-viewer)
