#include "MedVisDisplayCheck.h"

#include <X11/Xlib.h>

#include <cstdlib>

namespace
{
bool Empty(const char* value)
{
  return !value || !*value;
}
}

bool medvis::CanReachDisplay(std::string& why)
{
  const char* platform = std::getenv("QT_QPA_PLATFORM");
  if (!Empty(platform) ? std::string(platform).rfind("xcb", 0) != 0
                       : !Empty(std::getenv("WAYLAND_DISPLAY")))
  {
    return true; // not X11: Qt's own plugin decides
  }
  const char* display = std::getenv("DISPLAY");
  if (Empty(display))
  {
    why = "no X display: DISPLAY is not set (run it on a desktop, or headless inside an X server "
          "such as `xvfb-run -s -noreset medvis-viewer ...`; medvis-render renders without one)";
    return false;
  }
  Display* connection = XOpenDisplay(nullptr);
  if (!connection)
  {
    why = std::string("cannot connect to the X display \"") + display +
      "\" (DISPLAY): no server there, or access refused (XAUTHORITY)";
    return false;
  }
  XCloseDisplay(connection);
  return true;
}
