#include "MedVisPresetAdapter.h"

#include "vtkMedVisRaycastMapper.h"
#include "vtkVolumeProperty.h"

#ifdef MEDVIS_VIEWER_HAVE_PRESETS
#include "vtkMedVisPresetLibrary.h"
#endif

#ifdef MEDVIS_VIEWER_HAVE_PRESETS
namespace
{
vtkMedVisPresetLibrary* Lib(const vtkSmartPointer<vtkObject>& o)
{
  return static_cast<vtkMedVisPresetLibrary*>(o.Get());
}
}
#endif

MedVisPresetAdapter::MedVisPresetAdapter()
{
#ifdef MEDVIS_VIEWER_HAVE_PRESETS
  auto library = vtkSmartPointer<vtkMedVisPresetLibrary>::New();
  if (library->LoadBuiltInPresets() && library->GetNumberOfPresets() > 0)
  {
    this->Library = library;
    this->Available = true;
  }
  else
  {
    this->Reason = "the built-in presets of MedVis::Presets could not be loaded";
  }
#else
  this->Reason = "this viewer was built without the MedVis::Presets module";
#endif
}

MedVisPresetAdapter::~MedVisPresetAdapter() = default;

int MedVisPresetAdapter::GetNumberOfPresets() const
{
#ifdef MEDVIS_VIEWER_HAVE_PRESETS
  return this->Available ? Lib(this->Library)->GetNumberOfPresets() : 0;
#else
  return 0;
#endif
}

bool MedVisPresetAdapter::HasPreset(const QString& name) const
{
#ifdef MEDVIS_VIEWER_HAVE_PRESETS
  return this->Available && Lib(this->Library)->FindPreset(name.toUtf8().constData()) >= 0;
#else
  (void)name;
  return false;
#endif
}

namespace
{
QString Text(const char* s)
{
  return s ? QString::fromUtf8(s) : QString();
}
}

QString MedVisPresetAdapter::GetName(int i) const
{
#ifdef MEDVIS_VIEWER_HAVE_PRESETS
  return this->Available ? Text(Lib(this->Library)->GetPresetName(i)) : QString();
#else
  (void)i;
  return QString();
#endif
}

QString MedVisPresetAdapter::GetDescription(int i) const
{
#ifdef MEDVIS_VIEWER_HAVE_PRESETS
  return this->Available ? Text(Lib(this->Library)->GetPresetDescription(i)) : QString();
#else
  (void)i;
  return QString();
#endif
}

QString MedVisPresetAdapter::GetModality(int i) const
{
#ifdef MEDVIS_VIEWER_HAVE_PRESETS
  return this->Available ? Text(Lib(this->Library)->GetPresetModality(i)) : QString();
#else
  (void)i;
  return QString();
#endif
}

bool MedVisPresetAdapter::GetWindowLevel(const QString& name, double& window, double& level) const
{
#ifdef MEDVIS_VIEWER_HAVE_PRESETS
  return this->Available &&
    Lib(this->Library)->GetPresetWindowLevel(name.toUtf8().constData(), window, level);
#else
  (void)name;
  (void)window;
  (void)level;
  return false;
#endif
}

int MedVisPresetAdapter::GetBlendMode(const QString& name) const
{
#ifdef MEDVIS_VIEWER_HAVE_PRESETS
  return this->Available ? Lib(this->Library)->GetPresetBlendMode(name.toUtf8().constData()) : -1;
#else
  (void)name;
  return -1;
#endif
}

bool MedVisPresetAdapter::Apply(const QString& name, vtkVolumeProperty* property,
  vtkMedVisRaycastMapper* mapper, QString& error, double window, double level)
{
  if (!this->Available)
  {
    error = this->Reason;
    return false;
  }
#ifdef MEDVIS_VIEWER_HAVE_PRESETS
  const QByteArray key = name.toUtf8();
  if (Lib(this->Library)->FindPreset(key.constData()) < 0)
  {
    error = QString("no preset named \"%1\"").arg(name);
    return false;
  }
  if (!Lib(this->Library)->Apply(key.constData(), property, mapper, window, level))
  {
    error = QString("preset \"%1\" could not be applied").arg(name);
    return false;
  }
  return true;
#else
  (void)name;
  (void)property;
  (void)mapper;
  (void)window;
  (void)level;
  return false;
#endif
}
