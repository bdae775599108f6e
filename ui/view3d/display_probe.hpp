#pragma once

namespace talus::ui {

/// Whether an X server answers on $DISPLAY. Debian's VTK has only an X back end and aborts the process when
/// it cannot open one, so every VTK render window is created only after this said yes.
bool x_display_available();

}  // namespace talus::ui
