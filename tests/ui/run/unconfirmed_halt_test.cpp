// Issue 23.1 on the console: against a device that answers the emergency stop still moving (talus-devsim
// --fault ignore-stop@0 on a pseudo-terminal, in real time), no screen says the platform was halted. The Run
// screen's banner and its acknowledge panel, and the indicator beside the tabs on every screen, say that the
// device did not confirm the stop and that the platform's hardware stop comes first.
#include <QComboBox>
#include <QProcess>
#include <QPushButton>
#include <QSignalSpy>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QtTest>

#include "run/acknowledge_panel.hpp"
#include "run/fault_banner.hpp"
#include "run/run_screen.hpp"
#include "shell/device_activity_indicator.hpp"
#include "shell/main_window.hpp"
#include "support/checklist_answers.hpp"
#include "support/clinic_fixture.hpp"
#include "support/clinic_scratch.hpp"
#include "support/console_settings_in.hpp"
#include "support/plans.hpp"
#include "support/profiles.hpp"
#include "support/ui_test_support.hpp"
#include "talus/clinic/run_service.hpp"
#include "view3d/platform_view.hpp"

using talus::ui::MainWindow;

namespace {

/// talus-devsim with a fault, on a pseudo-terminal: "serial:/dev/pts/N", empty when it did not start.
class LyingDevsim {
  public:
    explicit LyingDevsim(const QString& fault) {
        process_.setProgram(QStringLiteral(TALUS_DEVSIM_PATH));
        process_.setArguments({QStringLiteral("--fault"), fault});
        process_.start();
        if (process_.waitForStarted() && process_.waitForReadyRead(10'000)) {
            device_ = QStringLiteral("serial:") + QString::fromUtf8(process_.readLine()).trimmed();
        }
    }
    ~LyingDevsim() {
        process_.terminate();
        if (!process_.waitForFinished(5'000)) {
            process_.kill();
            process_.waitForFinished();
        }
    }
    const QString& device() const { return device_; }

  private:
    QProcess process_;
    QString device_;
};

}  // namespace

class UnconfirmedHaltScreenTest : public QObject {
    Q_OBJECT
  private slots:
    void a_stop_the_device_did_not_confirm_is_said_as_such_on_every_screen() {
        const LyingDevsim devsim(QStringLiteral("ignore-stop@0"));
        QVERIFY2(!devsim.device().isEmpty(), "talus-devsim did not start");
        QTemporaryDir dir;
        MainWindow window(talus::ui::test::settings_in(dir), talus::testing::default_profile());
        window.resize(1280, 800);
        window.show();
        talus::sessions::NewPatient new_patient;
        new_patient.code = "STOP-01";
        new_patient.injured_side = talus::sessions::Side::kRight;
        window.clinic().select_patient(window.clinic().store()->add_patient(new_patient).id);
        window.clinic().set_run_plan(talus::testing::gentle_plan(5), std::nullopt);
        window.screens()->setCurrentWidget(window.run_screen());
        window.run_screen()->device_box()->setEditText(devsim.device());
        talus::ui::test::answer_checklist(*window.run_screen());
        QTest::mouseClick(window.run_screen()->start_button(), Qt::LeftButton);
        QVERIFY(window.run_service().running());
        QVERIFY(talus::testing::wait_until([&window] {
            const auto progress = window.run_service().progress();
            return progress && progress->plan_time_s > 0.3;
        }));
        QSignalSpy finished(&window.run_service(), &talus::clinic::RunService::finished);
        window.run_service().emergency_stop();
        QVERIFY(finished.wait(talus::testing::kRunTimeoutMs) || !finished.isEmpty());

        const QString banner = window.run_screen()->banner()->text();
        QVERIFY2(banner.contains(QStringLiteral("DID NOT CONFIRM THAT IT STOPPED")), qPrintable(banner));
        QVERIFY2(banner.contains(QStringLiteral("hardware emergency stop")), qPrintable(banner));
        QVERIFY2(!banner.contains(QStringLiteral("was halted")), qPrintable(banner));
        const QString verdict = window.run_screen()->view()->verdict();
        QVERIFY2(verdict.startsWith(QStringLiteral("The device did not confirm that it stopped")),
                 qPrintable(verdict));
        const QString panel = window.run_screen()->acknowledge_panel()->text();
        QVERIFY2(panel.contains(QStringLiteral("First press the platform's hardware emergency stop")),
                 qPrintable(panel));
        talus::ui::DeviceActivityIndicator* indicator = window.device_activity();
        for (int i = 0; i < window.screens()->count(); ++i) {
            window.screens()->setCurrentIndex(i);
            QVERIFY2(indicator->isVisible(), qPrintable(window.screens()->tabText(i)));
            QVERIFY2(indicator->text().contains(QStringLiteral("STOP NOT CONFIRMED")),
                     qPrintable(indicator->text()));
        }
        window.screens()->setCurrentWidget(window.run_screen());
        QTest::qWait(50);
        talus::ui::test::save_screenshot(window, QStringLiteral("run-halt-unconfirmed"));
    }
};

TALUS_UI_SUITE(run, UnconfirmedHaltScreenTest);
#include "unconfirmed_halt_test.moc"
