#pragma once
// What `talus` and `talus-screenshots` read from the command line and the saved settings before the main
// window opens: the settings to use, the profile they name, and what could not be used as saved.
#include <QCoreApplication>
#include <QString>

#include "common/wording.hpp"
#include "settings/console_settings.hpp"
#include "talus/kinematics/device_profile.hpp"

namespace talus::console {

struct ConsoleStart {
    ui::ConsoleSettings settings;
    kinematics::DeviceProfile profile;
    /// Shown in the window's banner: e.g. a saved profile file that no longer loads. Worded when shown, in
    /// the language the window installs.
    ui::Wording problem;
    /// Why the device must not move until the clinician chooses a profile (the saved one failed and the
    /// built-in default stands in for planning only); empty otherwise.
    ui::Wording run_block;
};

/// Options --language, --profile, --database override the saved settings for this start only. Exits
/// with status 2 and a message on stderr for an option it cannot use (an unknown language, a profile given
/// on the command line that does not load).
ConsoleStart prepare_console_start(QCoreApplication& app, const QString& description,
                                   const QStringList& extra_positional = {});

}  // namespace talus::console
