#include "MedVisScreenshot.h"

#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkUnsignedCharArray.h"
#include "vtkWindowToImageFilter.h"

#include <QImage>
#include <QSaveFile>
#include <QWidget>

namespace
{
bool WriteImage(const QImage& image, const QString& path, QString& error)
{
  if (image.isNull())
  {
    error = "there is no image to save";
    return false;
  }
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly))
  {
    error = QString("cannot write %1: %2").arg(path, file.errorString());
    return false;
  }
  if (!image.save(&file, "PNG"))
  {
    file.cancelWriting();
    error = QString("PNG encoding of %1 failed").arg(path);
    return false;
  }
  if (!file.commit())
  {
    error = QString("cannot write %1: %2").arg(path, file.errorString());
    return false;
  }
  return true;
}
}

bool medvis::SaveRenderWindowPNG(vtkRenderWindow* window, const QString& path, QString& error)
{
  if (!window)
  {
    error = "no render window";
    return false;
  }
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->ShouldRerenderOff(); // the caller has just rendered
  grab->Update();
  vtkImageData* image = grab->GetOutput();
  int dims[3];
  image->GetDimensions(dims);
  auto* pixels = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  if (!pixels || dims[0] < 1 || dims[1] < 1 || pixels->GetNumberOfComponents() != 3)
  {
    error = "the render window gave no RGB image";
    return false;
  }
  // VTK's rows run bottom-up, QImage's top-down.
  QImage qimage(dims[0], dims[1], QImage::Format_RGB888);
  const unsigned char* src = pixels->GetPointer(0);
  for (int y = 0; y < dims[1]; ++y)
  {
    std::copy(src + static_cast<size_t>(dims[1] - 1 - y) * dims[0] * 3,
      src + static_cast<size_t>(dims[1] - y) * dims[0] * 3, qimage.scanLine(y));
  }
  return WriteImage(qimage, path, error);
}

bool medvis::SaveWidgetPNG(QWidget* widget, const QString& path, QString& error)
{
  if (!widget)
  {
    error = "no widget";
    return false;
  }
  return WriteImage(widget->grab().toImage(), path, error);
}
