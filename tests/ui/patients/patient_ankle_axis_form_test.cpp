// The patient form takes the height of the patient's ankle axis above the foot plate in centimetres; its
// lowest value means "the device's", stored as none.
#include <QDoubleSpinBox>
#include <QLineEdit>
#include <QPushButton>
#include <QtTest>

#include "patients/patient_form.hpp"
#include "patients/patients_screen.hpp"
#include "support/clinic_fixture.hpp"
#include "support/ui_test_support.hpp"

using talus::ui::PatientsScreen;
using talus::ui::test::ClinicFixture;

class PatientAnkleAxisFormTest : public QObject {
    Q_OBJECT
  private slots:
    void the_height_is_typed_in_centimetres_and_kept_in_metres() {
        ClinicFixture fixture;
        PatientsScreen screen(fixture.clinic);
        screen.show();
        QTest::mouseClick(screen.new_patient_button(), Qt::LeftButton);
        QDoubleSpinBox* height = screen.form()->ankle_axis_height_box();
        QCOMPARE(height->value(), height->minimum());
        QCOMPARE(height->text(), QStringLiteral("the device's"));
        screen.form()->code_edit()->setText(QStringLiteral("ANK-1"));
        height->setValue(7.5);
        QCOMPARE(height->text(), QStringLiteral("7.5 cm"));
        QTest::mouseClick(screen.form()->save_button(), Qt::LeftButton);
        const auto stored = fixture.clinic.store()->patient_by_code("ANK-1");
        QVERIFY(stored.has_value());
        QCOMPARE(stored->ankle_axis_height_m.value_or(0.0), 0.075);
        QCOMPARE(fixture.clinic.ankle_axis_height_m(), 0.075);  // the chosen patient's own

        // Shown again for editing, then set back to the device's: stored as none, the profile's used.
        screen.form()->set_patient(*stored);
        QCOMPARE(height->value(), 7.5);
        height->setValue(height->minimum());
        QTest::mouseClick(screen.form()->save_button(), Qt::LeftButton);
        QVERIFY(!fixture.clinic.store()->patient_by_code("ANK-1")->ankle_axis_height_m.has_value());
        QCOMPARE(fixture.clinic.ankle_axis_height_m(), 0.08);
        // The spin box stops at the store's bound: a height it would refuse cannot be typed.
        QCOMPARE(height->maximum(), 30.0);
    }
};

TALUS_UI_SUITE(patients, PatientAnkleAxisFormTest);
#include "patient_ankle_axis_form_test.moc"
