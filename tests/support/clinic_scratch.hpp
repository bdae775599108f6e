#pragma once
// What the Qt-side tests share: a scratch clinic folder with one patient, the simulated device, a wait
// that turns the event loop, and what a run's log says about the streamer's own glide back to neutral.
#include <functional>
#include <optional>
#include <ostream>
#include <string>

#include <QString>
#include <QTemporaryDir>

#include "talus/clinic/device_setup.hpp"
#include "talus/kinematics/device_profile.hpp"
#include "talus/sessions/patient.hpp"
#include "talus/sessions/session_store.hpp"

/// GoogleTest shows a QString as its text.
inline void PrintTo(const QString& text, std::ostream* out) {
    *out << '"' << text.toStdString() << '"';
}

namespace talus::kinematics {
/// And a profile by its name (the fields that differ are beside the point of a failed comparison).
inline void PrintTo(const DeviceProfile& profile, std::ostream* out) {
    *out << "profile \"" << profile.name << '"';
}
}  // namespace talus::kinematics

namespace talus::testing {

/// Faster than real time, within what the simulated actuators and the watchdog allow on a loaded machine.
inline constexpr double kTimeScale = 4.0;
inline constexpr int kRunTimeoutMs = 120'000;

/// The simulated device with the shipped profile, kTimeScale times faster than real time.
clinic::DeviceSetup simulated_device();

/// A temporary folder with a database in it holding one patient (injured side: right).
class ScratchClinic {
  public:
    explicit ScratchClinic(const std::string& patient_code = "CLIN-0001");
    QString path(const QString& name) const { return dir_.filePath(name); }
    QString database_path() const { return path(QStringLiteral("clinic.sqlite")); }
    sessions::SessionStore& store() { return store_; }
    const sessions::Patient& patient() const { return patient_; }

  private:
    QTemporaryDir dir_;
    sessions::SessionStore store_;
    sessions::Patient patient_;
};

/// Turns the event loop until `done()` or `timeout_ms`; returns done().
bool wait_until(const std::function<bool()>& done, int timeout_ms = kRunTimeoutMs);

/// The fastest any angle turned (deg/s) in the glide to neutral the streamer made up after a stop, from the
/// run's log; empty when the log has no such glide.
std::optional<double> stop_glide_peak_speed_deg_s(const sessions::SessionStore& store, std::int64_t run_id);
/// Whether the run's events say the streamer homed the device, and whether it found it already homed.
bool run_homed_the_device(const sessions::SessionStore& store, std::int64_t run_id);
bool run_found_the_device_homed(const sessions::SessionStore& store, std::int64_t run_id);

}  // namespace talus::testing
