#pragma once
// A clinic for the clinical-screen suites: a fresh database in a temporary folder, the shipped profile,
// and a patient to work for.
#include <QTemporaryDir>

#include "talus/sessions/session_plan.hpp"
#include "talus/ui/clinic_context.hpp"

namespace talus::ui::test {

struct ClinicFixture {
    QTemporaryDir dir;
    ClinicContext clinic;
    ClinicFixture();
    QString path(const QString& name) const { return dir.filePath(name); }
    /// Adds a patient to the store and makes them the clinic's patient.
    sessions::Patient add_patient(const std::string& code);
};

/// A short valid plan: `repetitions` gentle dorsiflexions of +-5 degrees at 10 deg/s.
sessions::SessionPlan short_plan(int repetitions);

}  // namespace talus::ui::test
