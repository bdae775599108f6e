#include "view3d/display_probe.hpp"

#include <X11/Xlib.h>

namespace talus::ui {

bool x_display_available() {
    // Opening a connection is the only test that does not trust $DISPLAY to name a live server.
    Display* display = XOpenDisplay(nullptr);
    if (display == nullptr) {
        return false;
    }
    XCloseDisplay(display);
    return true;
}

}  // namespace talus::ui
