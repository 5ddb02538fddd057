set(classes
  vtkMedVisDICOMSeriesReader)

# The reader's steps (not wrapped, not installed), each with unit tests of its own
# (Testing/Cxx/TestMedVisDICOMSteps.cxx); included as "Private/vtkMedVisDICOM*.h".
set(private_steps
  Private/vtkMedVisDICOMOutputType
  Private/vtkMedVisDICOMPixelDecoder
  Private/vtkMedVisDICOMScanner
  Private/vtkMedVisDICOMSliceGeometry
  Private/vtkMedVisDICOMStackCorrection)
set(private_sources)
set(private_headers Private/vtkMedVisDICOMHeader.h)
foreach(step IN LISTS private_steps)
  list(APPEND private_sources "${step}.cxx")
  list(APPEND private_headers "${step}.h")
endforeach()

vtk_module_add_module(MedVis::DICOMSeries
  CLASSES         ${classes}
  SOURCES         ${private_sources}
  PRIVATE_HEADERS ${private_headers})

# DCMTK stays PRIVATE: no DCMTK type appears in our headers, so MedVis's installed config and
# downstream projects never need to find it (a shared library's private links are not exported).
# dcmdata parses and decodes RLE, dcmjpeg decodes JPEG baseline/extended/lossless, dcmjpls
# decodes JPEG-LS. dcmimgle/dcmimage are not used: we apply the modality LUT ourselves.
vtk_module_find_package(PRIVATE PACKAGE DCMTK)
vtk_module_link(MedVis::DICOMSeries PRIVATE DCMTK::dcmdata DCMTK::dcmjpeg DCMTK::dcmjpls)
