// The Workspace screen's forces: the support load's worst leg force along each movement beside the
// violins (from the requirements' own grid code), and the paper's requirements as a table, with the mass
// "unknown" when the profile gives no component masses.
#include <QSignalSpy>
#include <QTableView>
#include <QtTest>

#include "charts/axis_force_chart.hpp"
#include "support/clinic_fixture.hpp"
#include "support/profiles.hpp"
#include "support/ui_test_support.hpp"
#include "workspace/requirements_table_model.hpp"
#include "workspace/workspace_screen.hpp"

using talus::ui::RequirementsTableModel;
using talus::ui::WorkspaceScreen;

namespace {

int row_named(const talus::kinematics::RequirementsReport& report, const std::string& name) {
    for (std::size_t i = 0; i < report.rows.size(); ++i) {
        if (report.rows[i].name == name) {
            return static_cast<int>(i);
        }
    }
    return -1;
}

}  // namespace

class WorkspaceForcesTest : public QObject {
    Q_OBJECT
  private slots:
    void the_worst_force_per_movement_peaks_at_the_support_requirements_row() {
        WorkspaceScreen screen;
        screen.resize(1280, 800);
        screen.set_profile(talus::testing::default_profile());
        QSignalSpy shown(&screen, &WorkspaceScreen::analysis_shown);
        screen.show();
        QVERIFY(shown.wait(120000));
        const auto& analysis = *screen.analysis();
        // One point per degree of each movement's clinical range: abduction 21, dorsiflexion 51, eversion 31.
        QCOMPARE(screen.force_chart()->point_count(talus::kinematics::kPsi), 21);
        QCOMPARE(screen.force_chart()->point_count(talus::kinematics::kTheta), 51);
        QCOMPARE(screen.force_chart()->point_count(talus::kinematics::kPhi), 31);
        const int support = row_named(analysis.requirements, "support");
        QVERIFY(support >= 0);
        const double support_n = *analysis.requirements.rows[static_cast<std::size_t>(support)].measured;
        // The requirements judge both feet, the plot the chosen one: its peak is at most the row's, and on
        // the default device the right foot's is the row's.
        for (std::size_t axis = 0; axis < 3; ++axis) {
            double peak = 0.0;
            for (const auto& slice : analysis.support_force_by_axis[axis]) {
                peak = std::max(peak, slice.worst.max_abs_leg_force_n);
            }
            QVERIFY2(peak <= support_n + 1e-9, qPrintable(QString::number(peak)));
            QVERIFY2(peak > 300.0, qPrintable(QString::number(peak)));  // above the rating somewhere
        }
        QVERIFY(screen.force_chart()->force_axis_max() >= support_n);
        QCOMPARE(analysis.force_rating_n, std::optional<double>(300.0));
        talus::ui::test::save_screenshot(screen, QStringLiteral("workspace-forces"));
    }

    void the_requirements_table_says_what_is_met_and_what_is_unknown() {
        WorkspaceScreen screen;
        screen.set_profile(talus::testing::default_profile());
        QSignalSpy shown(&screen, &WorkspaceScreen::analysis_shown);
        screen.show();
        QVERIFY(shown.wait(120000));
        RequirementsTableModel* model = screen.requirements_model();
        QCOMPARE(screen.requirements_view()->model(), model);
        const auto& report = screen.analysis()->requirements;
        QCOMPARE(model->rowCount(), static_cast<int>(report.rows.size()));
        QCOMPARE(model->columnCount(), 5);
        QCOMPARE(model->headerData(RequirementsTableModel::kHow, Qt::Horizontal).toString(),
                 QStringLiteral("How it was computed"));
        const auto cell = [&](const std::string& name, int column) {
            return model->index(row_named(report, name), column).data().toString();
        };
        QCOMPARE(cell("mass", RequirementsTableModel::kMeasured), QStringLiteral("unknown"));
        QCOMPARE(cell("mass", RequirementsTableModel::kMet), QStringLiteral("unknown"));
        QCOMPARE(cell("mass", RequirementsTableModel::kBound), QStringLiteral("2.50 kg"));
        QCOMPARE(cell("support", RequirementsTableModel::kMet), QStringLiteral("no"));
        QCOMPARE(cell("support", RequirementsTableModel::kBound), QStringLiteral("300 N"));
        QCOMPARE(cell("range_dorsiflexion", RequirementsTableModel::kRequirement),
                 QStringLiteral("Reach 30.0° dorsiflexion"));
        QCOMPARE(cell("range_plantarflexion", RequirementsTableModel::kRequirement),
                 QStringLiteral("Reach 20.0° plantarflexion"));
        QCOMPARE(cell("range_dorsiflexion", RequirementsTableModel::kMet), QStringLiteral("yes"));
        QCOMPARE(cell("ankle_shift", RequirementsTableModel::kMeasured), QStringLiteral("5.2 cm"));
        // The engineer's account is behind each row.
        QVERIFY(model->index(row_named(report, "support"), RequirementsTableModel::kRequirement)
                    .data(Qt::ToolTipRole)
                    .toString()
                    .contains(QStringLiteral("statics")));
        // A profile with no rating: the force rows have no bound to judge by.
        talus::kinematics::DeviceProfile unrated = talus::testing::default_profile();
        unrated.max_actuator_force_n.reset();
        screen.set_profile(unrated);
        QVERIFY(shown.wait(120000));
        QCOMPARE(cell("support", RequirementsTableModel::kBound), QStringLiteral("none given"));
        QVERIFY(!screen.analysis()->force_rating_n.has_value());
    }
};

TALUS_UI_SUITE(workspace, WorkspaceForcesTest);
#include "workspace_forces_test.moc"
