#pragma once
// A clinic for the clinical-screen suites: a fresh database in a temporary folder, the shipped profile,
// the run service its screens move the device through, the plan being composed, and a patient to work
// for.
#include <optional>

#include <QTemporaryDir>
#include <QWidget>

#include "talus/clinic/clinic.hpp"
#include "talus/clinic/plan_document.hpp"
#include "talus/clinic/run_service.hpp"
#include "talus/sessions/session_plan.hpp"

namespace talus::ui::test {

struct ClinicFixture {
    QTemporaryDir dir;
    clinic::RunService runs;
    clinic::Clinic clinic{runs};
    clinic::PlanDocument document;
    ClinicFixture();
    /// Ends a run still playing (a test that failed mid-run) while the clinic's store lives: members go in
    /// reverse order, the clinic and its store before the run service that logs into it.
    ~ClinicFixture();
    ClinicFixture(const ClinicFixture&) = delete;
    ClinicFixture& operator=(const ClinicFixture&) = delete;
    QString path(const QString& name) const { return dir.filePath(name); }
    /// Adds a patient to the store and makes them the clinic's patient; their injured side (the foot the Run
    /// screen preselects) is the right one unless told otherwise.
    sessions::Patient add_patient(const std::string& code,
                                  std::optional<sessions::Side> injured_side = sessions::Side::kRight);
};

/// When TALUS_SCREENSHOT_DIR is set, saves a picture of the widget there as NAME.png (to look at the
/// screens as a user would, under Xvfb); does nothing otherwise.
void save_screenshot(QWidget& widget, const QString& name);

}  // namespace talus::ui::test
