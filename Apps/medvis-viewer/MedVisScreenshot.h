/**
 * @file   MedVisScreenshot.h
 * @brief  PNG screenshots of the 3D view or of a whole window, never half-written.
 *
 * The image is encoded in memory and written through QSaveFile (a temporary file beside the
 * target, renamed over it only once complete), so a failure leaves any previous file intact and
 * never a truncated PNG.
 */
#ifndef MedVisScreenshot_h
#define MedVisScreenshot_h

#include <QString>

class QWidget;
class vtkRenderWindow;

namespace medvis
{
/** Saves `window`'s colour buffer (RGB) as a PNG at `path`; render it just before. */
bool SaveRenderWindowPNG(vtkRenderWindow* window, const QString& path, QString& error);
/** Saves what `widget` shows (OpenGL children included) as a PNG at `path`. */
bool SaveWidgetPNG(QWidget* widget, const QString& path, QString& error);
}

#endif
