// The workspace screen computes off the UI thread and shows violins against the clinical range.
#include "workspace/workspace_screen.hpp"

#include <QComboBox>
#include <QLabel>
#include <QSignalSpy>
#include <QtTest>

#include "charts/violin_chart.hpp"
#include "settings/profile_source.hpp"
#include "support/profiles.hpp"
#include "support/ui_test_support.hpp"

using talus::ui::WorkspaceScreen;

class WorkspaceScreenTest : public QObject {
    Q_OBJECT
  private slots:
    void nothing_is_computed_until_the_screen_is_shown() {
        WorkspaceScreen screen;
        screen.set_profile(talus::testing::default_profile());
        QTest::qWait(50);
        QVERIFY(!screen.busy());
        QVERIFY(!screen.analysis().has_value());
    }

    void shows_violins_and_the_margin_without_blocking_the_window() {
        WorkspaceScreen screen;
        screen.set_profile(talus::testing::default_profile());
        QSignalSpy shown(&screen, &WorkspaceScreen::analysis_shown);
        screen.show();
        QVERIFY(screen.busy());  // off the UI thread: show() came back before the sweep finished
        QVERIFY(screen.summary()->text().startsWith(QStringLiteral("Computing")));
        QVERIFY(shown.wait(120000));
        const auto& analysis = *screen.analysis();
        QCOMPARE(analysis.workspace.samples, 61);
        QVERIFY(analysis.workspace.reachable > 0);
        QVERIFY(analysis.workspace.reachable <= analysis.workspace.evaluated);
        for (int axis = 0; axis < 3; ++axis) {
            const auto& density = analysis.workspace.axes[static_cast<std::size_t>(axis)].density;
            QCOMPARE(screen.chart()->violin_point_count(axis), 2 * (static_cast<int>(density.size()) + 2));
        }
        const QString summary = screen.summary()->text();
        QVERIFY(summary.contains(QStringLiteral("Dorsiflexion / plantarflexion")));
        QVERIFY(summary.contains(QStringLiteral("Singularity margin")));
        QVERIFY(!summary.contains(QStringLiteral("theta")));
    }

    void the_movements_and_the_range_are_those_of_the_chosen_foot() {
        WorkspaceScreen screen;
        screen.set_profile(talus::testing::default_profile());
        QSignalSpy shown(&screen, &WorkspaceScreen::analysis_shown);
        screen.show();
        QVERIFY(shown.wait(120000));
        const auto right = *screen.analysis();
        QVERIFY(right.side == talus::kinematics::FootSide::kRight);
        QVERIFY(screen.summary()->text().contains(QStringLiteral("For a right foot")));
        screen.foot_box()->setCurrentIndex(screen.foot_box()->findText(QStringLiteral("Left foot")));
        QVERIFY(shown.wait(120000));
        const auto left = *screen.analysis();
        QVERIFY(left.side == talus::kinematics::FootSide::kLeft);
        QVERIFY(screen.summary()->text().contains(QStringLiteral("For a left foot")));
        // The same sweep of the platform: the foot's eversion and abduction are mirrored between the feet
        // (eversion is +phi for a right foot, -phi for a left one; abduction the other way), dorsiflexion
        // not.
        for (const int axis : {talus::kinematics::kPsi, talus::kinematics::kPhi}) {
            const auto& r = right.workspace.axes[static_cast<std::size_t>(axis)];
            const auto& l = left.workspace.axes[static_cast<std::size_t>(axis)];
            QCOMPARE(l.min, -r.max);
            QCOMPARE(l.max, -r.min);
        }
        QCOMPARE(left.workspace.axes[1].min, right.workspace.axes[1].min);
        QCOMPARE(left.clinical_range, right.clinical_range);  // the range is the foot's, as written
        QVERIFY(left.coverage.covered() && right.coverage.covered());
    }

    void a_new_profile_is_analysed_again() {
        WorkspaceScreen screen;
        screen.set_profile(talus::testing::default_profile());
        QSignalSpy shown(&screen, &WorkspaceScreen::analysis_shown);
        screen.show();
        QVERIFY(shown.wait(120000));
        const auto first = screen.analysis()->workspace.reachable;
        screen.set_profile(talus::ui::load_profile(talus::ui::kBuiltinPaperProfile));
        QVERIFY(shown.wait(120000));
        QCOMPARE(screen.analysis()->profile_name,
                 talus::ui::load_profile(talus::ui::kBuiltinPaperProfile).name);
        Q_UNUSED(first);
    }
};

TALUS_UI_SUITE(workspace, WorkspaceScreenTest);
#include "workspace_screen_test.moc"
