set(classes
  vtkMedVisVolumeFileReader)

vtk_module_add_module(MedVis::VolumeIO
  CLASSES ${classes})
