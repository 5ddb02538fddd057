vtk_module_add_module(MedVis::ParaViewVolume
  CLASSES vtkMedVisVolumeRepresentation)
paraview_add_server_manager_xmls(
  XMLS MedVisVolumeRepresentation.xml)
