// The 3D view marks the ankle's axis where the pose carries it and where it is at neutral: the shift is the
// kinematics core's at the height set (the patient's, else the profile's), and under Xvfb the picture
// follows that height.
#include <cmath>

#include <QtTest>

#include "support/clinic_fixture.hpp"
#include "support/profiles.hpp"
#include "support/ui_test_support.hpp"
#include "talus/kinematics/mechanism.hpp"
#include "view3d/platform_view.hpp"

using talus::ui::PlatformView;
namespace test = talus::ui::test;

class AnkleAxisViewTest : public QObject {
    Q_OBJECT
  private slots:
    void the_shift_is_the_cores_at_the_height_set() {
        PlatformView view;
        view.resize(640, 520);
        talus::kinematics::DeviceProfile profile = talus::testing::default_profile();
        profile.ankle_axis_height_m = 0.1;
        view.set_mechanism(talus::kinematics::make_mechanism(profile));
        view.show();
        QCOMPARE(view.ankle_axis_height_m(), 0.1);  // the profile's, until told
        view.set_commanded({0.0, 30.0, 0.0});
        QVERIFY(std::abs(view.ankle_axis_shift_m() - 2 * 0.105 * std::sin(M_PI / 12)) < 1e-12);
        view.set_ankle_axis_height(0.08);
        QVERIFY(std::abs(view.ankle_axis_shift_m() - 0.0440) < 5e-5);
        view.set_commanded({10.0, 0.0, 0.0});  // abduction turns about the axis through it: no shift
        QVERIFY(view.ankle_axis_shift_m() < 1e-12);
    }

    void the_picture_follows_the_ankle_height() {
        if (!test::expect_3d()) {
            return;  // the placeholder is platform_view_test's
        }
        PlatformView view;
        view.resize(640, 520);
        view.set_mechanism(talus::kinematics::make_mechanism(talus::testing::default_profile()));
        view.show();
        QTest::qWait(20);
        view.set_commanded({0.0, 30.0, 0.0});
        const QImage at_8_cm = view.render_frame();
        view.set_ankle_axis_height(0.14);
        const QImage at_14_cm = view.render_frame();
        QVERIFY2(test::differing_pixels(at_8_cm, at_14_cm) > 50,
                 qPrintable(QString::number(test::differing_pixels(at_8_cm, at_14_cm))));
        view.set_ankle_axis_height(0.08);
        QCOMPARE(test::differing_pixels(at_8_cm, view.render_frame()), 0);
        test::save_screenshot(view, QStringLiteral("view3d-ankle-axis"));
    }
};

TALUS_UI_SUITE(view3d, AnkleAxisViewTest);
#include "ankle_axis_view_test.moc"
