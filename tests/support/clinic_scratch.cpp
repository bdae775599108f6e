#include "clinic_scratch.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <QCoreApplication>
#include <QDeadlineTimer>
#include <QThread>

#include "profiles.hpp"

namespace talus::testing {

namespace {

sessions::SessionStore open_store(const QTemporaryDir& dir) {
    if (!dir.isValid()) {
        throw std::runtime_error("no temporary folder for the test database");
    }
    return sessions::SessionStore(
        std::filesystem::path(dir.filePath(QStringLiteral("clinic.sqlite")).toStdString()));
}

sessions::Patient add_patient(sessions::SessionStore& store, const std::string& code) {
    sessions::NewPatient fields;
    fields.code = code;
    fields.name = "Test " + code;
    fields.injured_side = sessions::Side::kRight;  // a run needs the foot on the platform
    return store.add_patient(fields);
}

bool any_event(const sessions::SessionStore& store, std::int64_t run_id,
               const std::function<bool(const std::string&)>& matches) {
    const auto events = store.events(run_id);
    return std::any_of(events.begin(), events.end(),
                       [&](const sessions::StoredEvent& stored) { return matches(stored.event.message); });
}

}  // namespace

clinic::DeviceSetup simulated_device() {
    return {QStringLiteral("sim"), default_profile(), kTimeScale};
}

ScratchClinic::ScratchClinic(const std::string& patient_code)
    : store_(open_store(dir_)), patient_(add_patient(store_, patient_code)) {}

bool wait_until(const std::function<bool()>& done, int timeout_ms) {
    const QDeadlineTimer deadline(timeout_ms);
    while (!done() && !deadline.hasExpired()) {
        QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
        QThread::msleep(5);
    }
    return done();
}

std::optional<double> stop_glide_peak_speed_deg_s(const sessions::SessionStore& store, std::int64_t run_id) {
    std::optional<double> glide_start_s;
    for (const sessions::StoredEvent& stored : store.events(run_id)) {
        if (stored.event.message.find("gliding to neutral") != std::string::npos) {
            glide_start_s = stored.event.t_s;
        }
    }
    if (!glide_start_s) {
        return std::nullopt;
    }
    std::optional<double> peak_rad_s;
    for (const sessions::LoggedSample& sample : store.samples(run_id)) {
        if (sample.commanded.t_s >= *glide_start_s &&
            sample.commanded.phase == sessions::SamplePhase::kGlide) {
            const double speed = sample.commanded.angular_velocity_rad_s.cwiseAbs().maxCoeff();
            peak_rad_s = std::max(peak_rad_s.value_or(0.0), speed);
        }
    }
    if (!peak_rad_s) {
        return std::nullopt;
    }
    return *peak_rad_s * 180.0 / std::numbers::pi;
}

bool run_homed_the_device(const sessions::SessionStore& store, std::int64_t run_id) {
    return any_event(store, run_id,
                     [](const std::string& message) { return message.rfind("homing: ", 0) == 0; });
}

bool run_found_the_device_homed(const sessions::SessionStore& store, std::int64_t run_id) {
    return any_event(store, run_id, [](const std::string& message) {
        return message.find("already homed") != std::string::npos;
    });
}

}  // namespace talus::testing
