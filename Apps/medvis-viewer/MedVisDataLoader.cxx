#include "MedVisDataLoader.h"

#include "vtkAlgorithm.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkMedVisDICOMSeriesReader.h"
#include "vtkMedVisHeadPhantomSource.h"
#include "vtkMedVisVolumeFileReader.h"
#include "vtkNew.h"
#include "vtkOBJReader.h"
#include "vtkPLYReader.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSTLReader.h"

#include <QDir>
#include <QFileInfo>

#include <cmath>
#include <iostream>

namespace
{
// Collects a reader's error (and warning) messages instead of letting VTK print them: the viewer
// shows the first error in a message box.
class MessageCatcher : public vtkCommand
{
public:
  static MessageCatcher* New() { return new MessageCatcher; }
  void Execute(vtkObject*, unsigned long event, void* data) override
  {
    const char* text = static_cast<const char*>(data);
    QString message = QString::fromUtf8(text ? text : "").trimmed();
    // VTK's messages start with "ERROR: In file, line N\nvtkClass (0x...): text": keep the text.
    const int cut = message.lastIndexOf("): ");
    if (cut >= 0)
    {
      message = message.mid(cut + 3).trimmed();
    }
    if (event == vtkCommand::ErrorEvent)
    {
      if (this->Error.isEmpty())
      {
        this->Error = message;
      }
    }
  }
  void Watch(vtkObject* object)
  {
    object->AddObserver(vtkCommand::ErrorEvent, this);
    object->AddObserver(vtkCommand::WarningEvent, this);
  }
  QString Error;
};

QString Describe(const QString& what, const QString& why)
{
  return why.isEmpty() ? what : what + ":\n" + why;
}
}

MedVisDataLoader::MedVisDataLoader() = default;
MedVisDataLoader::~MedVisDataLoader() = default;

bool MedVisDataLoader::CheckVolume(vtkImageData* image, QString& error)
{
  if (!image || image->GetNumberOfPoints() < 8)
  {
    error = "no image data was read";
    return false;
  }
  int dims[3];
  image->GetDimensions(dims);
  if (dims[0] < 2 || dims[1] < 2 || dims[2] < 2)
  {
    error = QString("the image is %1x%2x%3: a volume needs at least 2 samples along each axis")
              .arg(dims[0])
              .arg(dims[1])
              .arg(dims[2]);
    return false;
  }
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  if (!scalars)
  {
    error = "the image has no point scalars";
    return false;
  }
  if (scalars->GetNumberOfComponents() != 1)
  {
    error = QString("the image has %1 components per voxel; the viewer shows single-component "
                    "(grey-value) volumes only")
              .arg(scalars->GetNumberOfComponents());
    return false;
  }
  double range[2];
  scalars->GetRange(range);
  if (!std::isfinite(range[0]) || !std::isfinite(range[1]))
  {
    error = "the image holds non-finite values";
    return false;
  }
  return true;
}

bool MedVisDataLoader::OpenDICOMFolder(const QString& folder, QString& error)
{
  this->Series.clear();
  this->Folder.clear();
  QFileInfo info(folder);
  if (!info.isDir() || !info.isReadable())
  {
    error = QString("%1 is not a readable folder").arg(folder);
    return false;
  }
  this->Reader = vtkSmartPointer<vtkMedVisDICOMSeriesReader>::New();
  vtkNew<MessageCatcher> catcher;
  catcher->Watch(this->Reader);
  this->Reader->SetDirectoryName(QDir(folder).absolutePath().toUtf8().constData());
  this->Reader->UpdateInformation();
  const int n = this->Reader->GetNumberOfSeries();
  if (n <= 0)
  {
    error = Describe(QString("No DICOM image series found in %1").arg(folder), catcher->Error);
    this->Reader = nullptr;
    return false;
  }
  for (int i = 0; i < n; ++i)
  {
    MedVisSeriesInfo s;
    s.UID = QString::fromUtf8(this->Reader->GetSeriesUID(i));
    s.Description = QString::fromUtf8(this->Reader->GetSeriesDescriptionOf(i));
    s.Modality = QString::fromUtf8(this->Reader->GetSeriesModality(i));
    s.Columns = this->Reader->GetSeriesColumns(i);
    s.Rows = this->Reader->GetSeriesRows(i);
    s.Slices = this->Reader->GetSeriesNumberOfSlices(i);
    this->Series.push_back(s);
  }
  this->Folder = folder;
  return true;
}

int MedVisDataLoader::GetDefaultSeries() const
{
  int best = this->Series.empty() ? -1 : 0;
  for (int i = 1; i < static_cast<int>(this->Series.size()); ++i)
  {
    if (this->Series[i].Slices > this->Series[best].Slices)
    {
      best = i;
    }
  }
  return best;
}

bool MedVisDataLoader::ReadDICOMSeries(int index, MedVisVolume& out, QString& error)
{
  if (!this->Reader || index < 0 || index >= static_cast<int>(this->Series.size()))
  {
    error = "no DICOM series to read (open a folder first)";
    return false;
  }
  vtkNew<MessageCatcher> catcher;
  catcher->Watch(this->Reader);
  this->Reader->SetSeriesIndex(index);
  this->Reader->SetCorrectGantryTilt(!this->RawGeometry);
  this->Reader->SetResampleToUniformSpacing(!this->RawGeometry);
  this->Reader->Update();
  vtkImageData* image = this->Reader->GetOutput();
  QString why;
  if (!catcher->Error.isEmpty() || !CheckVolume(image, why))
  {
    error = Describe(QString("Could not read series %1 of %2").arg(index + 1).arg(this->Folder),
      catcher->Error.isEmpty() ? why : catcher->Error);
    return false;
  }
  out.Image = vtkSmartPointer<vtkImageData>::New();
  out.Image->DeepCopy(image);
  const MedVisSeriesInfo& s = this->Series[index];
  out.Modality = s.Modality;
  out.Name =
    QString("%1 — %2 (%3, %4x%5x%6)")
      .arg(QFileInfo(this->Folder).fileName(),
        s.Description.isEmpty() ? QString("series %1").arg(index + 1) : s.Description, s.Modality)
      .arg(s.Columns)
      .arg(s.Rows)
      .arg(s.Slices);
  out.Hounsfield = (s.Modality == "CT");
  out.GeometryNote = QString::fromUtf8(this->Reader->GetGeometrySummary());
  if (this->Reader->GetNumberOfWindowPresets() > 0 && this->Reader->GetWindowWidth(0) > 0)
  {
    out.SliceWindow = this->Reader->GetWindowWidth(0);
    out.SliceLevel = this->Reader->GetWindowCenter(0);
  }
  return true;
}

bool MedVisDataLoader::ReadVolumeFile(const QString& path, MedVisVolume& out, QString& error)
{
  QFileInfo info(path);
  if (!info.isFile() || !info.isReadable())
  {
    error = QString("%1 is not a readable file").arg(path);
    return false;
  }
  const QByteArray name = info.absoluteFilePath().toUtf8();
  if (!vtkMedVisVolumeFileReader::CanReadFileName(name.constData()))
  {
    error = QString("%1: unknown volume format (open a DICOM folder, or a .vti, .mha, .mhd, "
                    ".nrrd, .nhdr, .nii or .nii.gz file)")
              .arg(path);
    return false;
  }
  // The shared guarded reader (MedVis::VolumeIO) checks each header against the file before
  // VTK's readers see it, exactly as medvis-render does: a bad file is an error, not a crash.
  vtkNew<vtkMedVisVolumeFileReader> reader;
  vtkNew<MessageCatcher> catcher;
  catcher->Watch(reader);
  reader->SetFileName(name.constData());
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  QString why;
  if (*reader->GetErrorMessage() || !catcher->Error.isEmpty() || !CheckVolume(image, why))
  {
    QString reason = QString::fromUtf8(reader->GetErrorMessage());
    const QString prefix = QString::fromUtf8(name) + ": ";
    if (reason.startsWith(prefix))
    {
      reason = reason.mid(prefix.size());
    }
    if (reason.isEmpty())
    {
      reason = catcher->Error.isEmpty() ? why : catcher->Error;
    }
    error = Describe(QString("Could not read %1").arg(path), reason);
    return false;
  }
  out.Image = vtkSmartPointer<vtkImageData>::New();
  out.Image->DeepCopy(image);
  out.Name = info.fileName();
  out.Modality.clear();
  out.Hounsfield = false;
  return true;
}

bool MedVisDataLoader::MakePhantom(int size, MedVisVolume& out, QString& error)
{
  vtkNew<vtkMedVisHeadPhantomSource> head;
  vtkNew<MessageCatcher> catcher;
  catcher->Watch(head);
  head->SetDimensions(size, size, size);
  head->Update();
  QString why;
  if (!catcher->Error.isEmpty() || !CheckVolume(head->GetOutput(), why))
  {
    error =
      Describe("Could not build the head phantom", catcher->Error.isEmpty() ? why : catcher->Error);
    return false;
  }
  out.Image = vtkSmartPointer<vtkImageData>::New();
  out.Image->ShallowCopy(head->GetOutput());
  out.Name = QString("built-in head phantom (%1^3)").arg(size);
  out.Modality = "CT";
  out.Hounsfield = true;
  out.Phantom = true;
  return true;
}

vtkSmartPointer<vtkPolyData> MedVisDataLoader::ReadMesh(const QString& path, QString& error)
{
  QFileInfo info(path);
  if (!info.isFile() || !info.isReadable())
  {
    error = QString("%1 is not a readable file").arg(path);
    return nullptr;
  }
  const QString suffix = info.suffix().toLower();
  const QByteArray name = info.absoluteFilePath().toUtf8();
  vtkSmartPointer<vtkAlgorithm> reader;
  if (suffix == "stl")
  {
    auto r = vtkSmartPointer<vtkSTLReader>::New();
    r->SetFileName(name.constData());
    reader = r;
  }
  else if (suffix == "obj")
  {
    auto r = vtkSmartPointer<vtkOBJReader>::New();
    r->SetFileName(name.constData());
    reader = r;
  }
  else if (suffix == "ply")
  {
    auto r = vtkSmartPointer<vtkPLYReader>::New();
    r->SetFileName(name.constData());
    reader = r;
  }
  else
  {
    error = QString("%1: unknown mesh format (STL, OBJ or PLY)").arg(path);
    return nullptr;
  }
  vtkNew<MessageCatcher> catcher;
  catcher->Watch(reader);
  reader->Update();
  vtkPolyData* mesh = vtkPolyData::SafeDownCast(reader->GetOutputDataObject(0));
  if (!catcher->Error.isEmpty() || !mesh || mesh->GetNumberOfCells() == 0)
  {
    error = Describe(QString("Could not read a surface from %1").arg(path),
      catcher->Error.isEmpty() ? QString("the file holds no polygons") : catcher->Error);
    return nullptr;
  }
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  copy->DeepCopy(mesh);
  return copy;
}
