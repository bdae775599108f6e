#pragma once
// A clinic with something in it, for talus-screenshots: one pseudonymous athlete three weeks after a lateral
// ankle sprain, three range-of-motion assessments a week apart, and one short session really run on the
// simulated device and logged, so that the patients, run, replay and progress screens show what they are
// for. Everything goes through the console's own screens and store, never around them.
#include <QString>

namespace talus::ui {
class MainWindow;
}

namespace talus::console {

/// Seeds the open database and runs the session (time-scaled); returns what went wrong, or an empty string.
QString seed_demo_clinic(ui::MainWindow& window);

}  // namespace talus::console
