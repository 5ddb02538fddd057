/**
 * @class   MedVisDataLoader
 * @brief   Turns what the user opens (a DICOM folder, a .vti/.mha/.mhd/.nrrd file, the built-in
 *          phantom, a surface mesh) into data the viewer can show, or into an error message.
 *
 * A DICOM folder is opened in two steps so that the viewer can ask which series to read when
 * the folder holds several: OpenDICOMFolder() scans the headers once (vtkMedVisDICOMSeriesReader,
 * pixel data untouched) and lists the series, ReadDICOMSeries() decodes the chosen one with the
 * same reader (no second scan). Every reader's VTK errors are caught and returned as text, never
 * printed and never fatal; the output is checked (points, one scalar component) and deep-copied so
 * that nothing re-executes behind the viewer's back.
 *
 * A DICOM series is read in its true geometry unless SetRawGeometry(true): the reader's
 * CorrectGantryTilt and ResampleToUniformSpacing are on, and what they did is the volume's
 * GeometryNote (one line, empty when the series needed nothing).
 *
 * Not done here: rendering, or choosing a transfer function (the viewer does that).
 * Cost: a deep copy of the volume on top of the reader's own output while loading.
 */
#ifndef MedVisDataLoader_h
#define MedVisDataLoader_h

#include "vtkSmartPointer.h"

#include <QString>
#include <vector>

class vtkImageData;
class vtkPolyData;
class vtkMedVisDICOMSeriesReader;

struct MedVisSeriesInfo
{
  QString UID;
  QString Description;
  QString Modality;
  int Columns = 0;
  int Rows = 0;
  int Slices = 0;
};

struct MedVisVolume
{
  vtkSmartPointer<vtkImageData> Image;
  QString Name;            // shown in the title bar
  QString Modality;        // "CT", "MR", ... ("" when unknown)
  bool Hounsfield = false; // values are CT numbers (CT DICOM, the phantom)
  bool Phantom = false;    // the built-in head (it has its own tuned look)
  // Grey window of the reslice planes: the series' first DICOM window, 400/40 for other CT data,
  // the data range otherwise (width 0: not known yet).
  double SliceWindow = 0.0;
  double SliceLevel = 0.0;
  // DICOM only: what the reader corrected (gantry tilt, uneven spacing) or, raw, left as stored;
  // vtkMedVisDICOMSeriesReader::GetGeometrySummary(). Empty when nothing needed correcting.
  QString GeometryNote;
};

class MedVisDataLoader
{
public:
  MedVisDataLoader();
  ~MedVisDataLoader();

  /** Scans a DICOM folder; false (and `error`) when it holds no readable series. */
  bool OpenDICOMFolder(const QString& folder, QString& error);
  /** The series found by the last OpenDICOMFolder(), in the reader's order. */
  const std::vector<MedVisSeriesInfo>& GetSeries() const { return this->Series; }
  /** Index of the series the reader picks by default (the one with the most slices). */
  int GetDefaultSeries() const;
  /** Decodes series `index` of the folder opened last. */
  bool ReadDICOMSeries(int index, MedVisVolume& out, QString& error);
  /** The folder opened last ("" after a failed open). */
  QString GetFolder() const { return this->Folder; }

  /**
   * Raw geometry: DICOM slices as stored, stacked along their normal, with no gantry-tilt
   * correction and no resampling of uneven spacing. Off by default (true geometry). Applies to
   * the next ReadDICOMSeries().
   */
  void SetRawGeometry(bool raw) { this->RawGeometry = raw; }
  bool GetRawGeometry() const { return this->RawGeometry; }

  /** A single-file volume: .vti (VTK XML), .mha/.mhd (MetaImage), .nrrd/.nhdr, read through
   *  vtkMedVisVolumeFileReader (headers checked against the file before VTK reads it). */
  static bool ReadVolumeFile(const QString& path, MedVisVolume& out, QString& error);
  /** The built-in CT-like head (vtkMedVisHeadPhantomSource) with `size`^3 samples. */
  static bool MakePhantom(int size, MedVisVolume& out, QString& error);
  /** A surface mesh: .stl, .obj, .ply. */
  static vtkSmartPointer<vtkPolyData> ReadMesh(const QString& path, QString& error);

  /** The checks every volume passes before the viewer takes it; false with a reason. */
  static bool CheckVolume(vtkImageData* image, QString& error);

private:
  MedVisDataLoader(const MedVisDataLoader&) = delete;
  void operator=(const MedVisDataLoader&) = delete;

  vtkSmartPointer<vtkMedVisDICOMSeriesReader> Reader;
  QString Folder;
  std::vector<MedVisSeriesInfo> Series;
  bool RawGeometry = false;
};

#endif
