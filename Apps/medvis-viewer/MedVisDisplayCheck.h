// Before QApplication exists: can Qt's window system be reached at all?
//
// Without an X display, Qt's xcb platform plugin does not return an error: it prints "could not
// connect to display" and aborts the process (qFatal). medvis-viewer checks first, so that a
// missing or unreachable display is a one-line message and an exit code, never SIGABRT.
// Cost: one XOpenDisplay/XCloseDisplay round trip at start-up.
#ifndef MedVisDisplayCheck_h
#define MedVisDisplayCheck_h

#include <string>

namespace medvis
{
// True when the Qt platform that will be used can reach its display. Only the X11 (xcb) platform
// is checked: QT_QPA_PLATFORM naming another platform (offscreen, wayland, ...), or a Wayland
// session without QT_QPA_PLATFORM, is left to Qt. On false, `why` says what is missing.
bool CanReachDisplay(std::string& why);
}

#endif
