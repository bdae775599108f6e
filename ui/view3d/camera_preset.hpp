#pragma once

namespace talus::ui {

/// Where the 3D view's camera looks from. kFreeOrbit is the three-quarter view the mouse then orbits.
enum class CameraPreset { kFront, kSide, kTop, kFreeOrbit };

}  // namespace talus::ui
