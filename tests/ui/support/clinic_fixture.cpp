#include "support/clinic_fixture.hpp"

#include <stdexcept>

#include <QDir>

#include "support/profiles.hpp"
#include "support/ui_test_support.hpp"

namespace talus::ui::test {

ClinicFixture::~ClinicFixture() {
    runs.shut_down();
}

ClinicFixture::ClinicFixture() {
    if (!dir.isValid()) {
        throw std::runtime_error("no temporary folder for the test database");
    }
    if (const QString problem = clinic.set_profile(testing::default_profile()); !problem.isEmpty()) {
        throw std::runtime_error(problem.toStdString());
    }
    const QString problem = clinic.open_database(path(QStringLiteral("clinic.sqlite")));
    if (!problem.isEmpty()) {
        throw std::runtime_error(problem.toStdString());
    }
}

sessions::Patient ClinicFixture::add_patient(const std::string& code,
                                             std::optional<sessions::Side> injured_side) {
    sessions::NewPatient fields;
    fields.code = code;
    fields.name = "Test " + code;
    fields.injured_side = injured_side;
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

}  // namespace talus::ui::test
