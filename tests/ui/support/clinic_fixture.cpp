#include "support/clinic_fixture.hpp"

#include <stdexcept>

#include <QDir>

#include "support/ui_test_support.hpp"

namespace talus::ui::test {

ClinicFixture::ClinicFixture() {
    if (!dir.isValid()) {
        throw std::runtime_error("no temporary folder for the test database");
    }
    if (const QString problem = clinic.set_profile(default_profile()); !problem.isEmpty()) {
        throw std::runtime_error(problem.toStdString());
    }
    const QString problem = clinic.open_database(path(QStringLiteral("clinic.sqlite")));
    if (!problem.isEmpty()) {
        throw std::runtime_error(problem.toStdString());
    }
}

sessions::Patient ClinicFixture::add_patient(const std::string& code) {
    sessions::NewPatient fields;
    fields.code = code;
    fields.name = "Test " + code;
    const sessions::Patient patient = clinic.store()->add_patient(fields);
    clinic.notify_patients_changed();
    clinic.select_patient(patient.id);
    return patient;
}

void save_screenshot(QWidget& widget, const QString& name) {
    const QByteArray folder = qgetenv("TALUS_SCREENSHOT_DIR");
    if (folder.isEmpty()) {
        return;
    }
    widget.grab().save(QDir(QString::fromLocal8Bit(folder)).filePath(name + QStringLiteral(".png")));
}

sessions::SessionPlan short_plan(int repetitions) {
    sessions::SessionPlan plan;
    plan.name = "Short dorsiflexion";
    sessions::Exercise exercise;
    exercise.movement = sessions::Movement::kDorsiflexion;
    exercise.from_deg = -5.0;
    exercise.to_deg = 5.0;
    exercise.speed_deg_s = 10.0;
    exercise.repetitions = repetitions;
    plan.exercises.push_back(exercise);
    return plan;
}

}  // namespace talus::ui::test
