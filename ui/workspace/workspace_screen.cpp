#include "workspace/workspace_screen.hpp"

#include <cmath>

#include <QComboBox>
#include <QEvent>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QSplitter>
#include <QTableView>
#include <QVBoxLayout>
#include <QtConcurrent>

#include "charts/axis_force_chart.hpp"
#include "charts/violin_chart.hpp"
#include "common/clinical_labels.hpp"
#include "common/split_on_first_show.hpp"
#include "workspace/requirements_table_model.hpp"

namespace talus::ui {

namespace {

/// A platform pose of the analysis in the words of its foot.
QString pose_in_words(const Eigen::Vector3d& platform_deg, kinematics::FootSide side) {
    return describe_pose(kinematics::clinical_angles(platform_deg, side));
}

QString distance_text(double distance_deg) {
    if (std::isinf(distance_deg)) {
        return WorkspaceScreen::tr("none found within ±90°");
    }
    if (distance_deg <= 0.0) {
        return WorkspaceScreen::tr("inside the clinical range");
    }
    return WorkspaceScreen::tr("%1° beyond the clinical range").arg(distance_deg, 0, 'f', 1);
}

QString coverage_text(const WorkspaceAnalysis& a) {
    const auto& c = a.coverage;
    if (c.covered()) {
        return WorkspaceScreen::tr(
                   "<b>The device reaches the whole clinical range</b> (%1 combined poses checked "
                   "at %2° steps); the tightest leg keeps %3 mm of stroke, at %4.")
            .arg(c.poses_checked)
            .arg(c.grid_step_deg, 0, 'f', 0)
            .arg(c.min_stroke_spare_m * 1000.0, 0, 'f', 1)
            .arg(pose_in_words(c.tightest_pose_deg, a.side));
    }
    QString text = WorkspaceScreen::tr(
                       "<b style='color:#b3261e'>The device does not reach the whole clinical "
                       "range</b>: %1 of %2 combined poses are out of reach.")
                       .arg(c.poses_unreachable)
                       .arg(c.poses_checked);
    if (c.first_unreachable_deg) {
        QStringList reasons;
        for (const auto& violation : c.first_unreachable_violations) {
            reasons << describe_violation(violation);
        }
        text += QLatin1Char(' ') +
                WorkspaceScreen::tr("For example %1: %2")
                    .arg(pose_in_words(*c.first_unreachable_deg, a.side), reasons.join(QLatin1Char(' ')));
    }
    return text;
}

QString margin_text(const WorkspaceAnalysis& a) {
    const auto& m = a.margin;
    QString text =
        WorkspaceScreen::tr(
            "<b>Singularity margin.</b> Worst conditioning inside the clinical range: "
            "%1 (at %2). Nearest ill-conditioned pose (condition above %3): %4. "
            "Nearest singular pose: %5.")
            .arg(m.worst_condition_in_range, 0, 'f', 1)
            .arg(pose_in_words(m.worst_pose_deg, a.side))
            .arg(m.condition_bound, 0, 'f', 0)
            .arg(distance_text(m.distance_to_ill_conditioned_deg), distance_text(m.distance_to_singular_deg));
    text += QLatin1Char(' ') +
            WorkspaceScreen::tr("From neutral, 1° of abduction changes a leg by %1 mm%2.")
                .arg(m.neutral_abduction_sensitivity_m_per_deg * 1000.0, 0, 'f', 3)
                .arg(m.neutral_abduction_sensitivity_m_per_deg < 1e-4
                         ? WorkspaceScreen::tr(": the device can hardly drive or sense abduction there")
                         : QString());
    return text;
}

QString axes_text(const WorkspaceAnalysis& a) {
    QStringList rows;
    for (int axis : {kinematics::kTheta, kinematics::kPhi, kinematics::kPsi}) {
        const auto& d = a.workspace.axes[static_cast<std::size_t>(axis)];
        const auto& range = a.clinical_range.axis(axis);
        const bool inside = d.min <= range.min_deg && d.max >= range.max_deg;
        rows << WorkspaceScreen::tr("%1: reachable %2, clinical %3%4")
                    .arg(movement_name(static_cast<kinematics::Axis>(axis)), describe_range(d.min, d.max),
                         describe_range(range.min_deg, range.max_deg),
                         inside ? QString() : WorkspaceScreen::tr(" (not all reachable)"));
    }
    return rows.join(QStringLiteral("<br>"));
}

}  // namespace

WorkspaceScreen::WorkspaceScreen(QWidget* parent)
    : QWidget(parent),
      heading_(new QLabel(this)),
      heading_words_(heading_),
      resolution_label_(new QLabel(this)),
      resolution_(new QComboBox(this)),
      foot_label_(new QLabel(this)),
      foot_(new QComboBox(this)),
      chart_(new ViolinChart(this)),
      force_chart_(new AxisForceChart(this)),
      requirements_model_(new RequirementsTableModel(this)),
      requirements_view_(new QTableView(this)),
      summary_(new QLabel(this)),
      summary_words_(summary_) {
    auto* layout = new QVBoxLayout(this);
    auto* top = new QHBoxLayout;
    heading_->setObjectName(QStringLiteral("workspace_heading"));
    top->addWidget(heading_, 1);
    top->addWidget(resolution_label_);
    resolution_->addItem(QString(), 61);  // worded in retranslate()
    resolution_->addItem(QString(), 150);
    top->addWidget(resolution_);
    top->addWidget(foot_label_);
    foot_->addItem(QString(), static_cast<int>(kinematics::FootSide::kRight));  // worded in retranslate()
    foot_->addItem(QString(), static_cast<int>(kinematics::FootSide::kLeft));
    foot_label_->setBuddy(foot_);
    resolution_label_->setBuddy(resolution_);
    top->addWidget(foot_);
    layout->addLayout(top);
    // The violins and the forces side by side; below them the requirements and, beside the table, the
    // findings (not under it: a wrapped label below a stretching widget inside a tab gets one line's height).
    auto* plots = new QWidget(this);
    auto* body = new QHBoxLayout(plots);
    body->setContentsMargins(0, 0, 0, 0);
    body->addWidget(chart_, 1);
    body->addWidget(force_chart_, 1);
    auto* findings = new QWidget(this);
    auto* below = new QHBoxLayout(findings);
    below->setContentsMargins(0, 0, 0, 0);
    summary_->setObjectName(QStringLiteral("workspace_summary"));
    summary_->setWordWrap(true);
    summary_->setTextFormat(Qt::RichText);
    summary_->setAlignment(Qt::AlignTop | Qt::AlignLeft);
    summary_->setFixedWidth(400);
    requirements_view_->setModel(requirements_model_);
    requirements_view_->setObjectName(QStringLiteral("requirements_table"));
    requirements_view_->setSelectionBehavior(QAbstractItemView::SelectRows);
    requirements_view_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    requirements_view_->setWordWrap(false);
    requirements_view_->verticalHeader()->hide();
    requirements_view_->horizontalHeader()->setStretchLastSection(true);
    requirements_view_->setTabKeyNavigation(false);
    // The plots above, the table below; the table scrolls rather than push the plots off a 800 px screen.
    auto* split = new QSplitter(Qt::Vertical, this);
    below->addWidget(requirements_view_, 1);
    below->addWidget(summary_);
    split->addWidget(plots);
    split->addWidget(findings);
    split_on_first_show(*split, {1, 1});
    layout->addWidget(split, 1);

    for (QComboBox* choice : {resolution_, foot_}) {
        connect(choice, &QComboBox::currentIndexChanged, this, [this] {
            stale_ = true;
            start_analysis();
        });
    }
    connect(&watcher_, &QFutureWatcher<Outcome>::finished, this, &WorkspaceScreen::show_analysis);
    retranslate();
}

void WorkspaceScreen::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) {
        retranslate();
    }
    QWidget::changeEvent(event);
}

void WorkspaceScreen::retranslate() {
    heading_words_.reword();
    resolution_label_->setText(tr("&Resolution:"));
    resolution_->setItemText(resolution_->findData(61), tr("Quick (61 per axis)"));
    resolution_->setItemText(resolution_->findData(150), tr("As the paper (150 per axis)"));
    foot_label_->setText(tr("&Foot:"));
    foot_->setItemText(foot_->findData(static_cast<int>(kinematics::FootSide::kRight)), tr("Right foot"));
    foot_->setItemText(foot_->findData(static_cast<int>(kinematics::FootSide::kLeft)), tr("Left foot"));
    summary_words_.reword();
    force_chart_->set_names(
        {movement_name(kinematics::kPsi), movement_name(kinematics::kTheta), movement_name(kinematics::kPhi)},
        tr("actuators' rating"), tr("angle of the movement (°)"), tr("force (N)"),
        analysis_
            ? tr("Hardest-working actuator, %1 N on the foot plate").arg(analysis_->support_load_n, 0, 'f', 0)
            : tr("Hardest-working actuator under the foot's load"));
    force_chart_->setToolTip(
        tr("For each movement held at an angle, the largest force any actuator needs over the rest of the "
           "clinical range with the paper's support load straight down anywhere on the foot plate."));
    requirements_model_->retranslate();
}

void WorkspaceScreen::set_profile(const kinematics::DeviceProfile& profile) {
    profile_ = profile;
    stale_ = true;
    heading_words_.show([name = QString::fromStdString(profile.name)] {
        return tr("Workspace of the device profile “%1”").arg(name);
    });
    if (isVisible()) {
        start_analysis();
    }
}

void WorkspaceScreen::showEvent(QShowEvent* event) {
    QWidget::showEvent(event);
    start_analysis();  // computed when first looked at, so that the console starts at once
}

void WorkspaceScreen::start_analysis() {
    if (!profile_ || !stale_ || watcher_.isRunning()) {
        return;  // a running analysis that went stale starts the next one when it finishes
    }
    stale_ = false;
    computing_ = true;
    summary_words_.show([name = QString::fromStdString(profile_->name)] {
        return tr("Computing the workspace of “%1”…").arg(name);
    });
    watcher_.setFuture(
        QtConcurrent::run([profile = *profile_, samples = resolution_->currentData().toInt(),
                           side = static_cast<kinematics::FootSide>(foot_->currentData().toInt())] {
            try {
                return Outcome{analyse_workspace(profile, samples, side), {}};
            } catch (const std::exception& error) {
                return Outcome{std::nullopt, QString::fromStdString(error.what())};
            }
        }));
}

void WorkspaceScreen::show_analysis() {
    if (stale_) {
        start_analysis();
        return;
    }
    computing_ = false;
    Outcome outcome = watcher_.result();
    if (!outcome.analysis) {
        summary_words_.show([error = outcome.error] {
            return tr("<b style='color:#b3261e'>The workspace could not be computed:</b> %1")
                .arg(error.toHtmlEscaped());
        });
        return;
    }
    analysis_ = std::move(outcome.analysis);
    const WorkspaceAnalysis& a = *analysis_;
    chart_->show_distributions(a.workspace.axes, a.clinical_range);
    std::array<QList<QPointF>, 3> forces;
    for (std::size_t axis = 0; axis < forces.size(); ++axis) {
        for (const kinematics::AxisSliceForce& slice : a.support_force_by_axis[axis]) {
            // A slice with a singular pose has no finite force to plot: it is a gap, and the table says so.
            if (slice.worst.all_solved()) {
                forces[axis].append({slice.angle_deg, slice.worst.max_abs_leg_force_n});
            }
        }
    }
    force_chart_->set_forces(forces);
    force_chart_->set_rating(a.force_rating_n);
    requirements_model_->set_report(a.requirements);
    requirements_view_->resizeColumnsToContents();
    retranslate();
    summary_words_.show([this] { return findings_text(); });
    emit analysis_shown();
}

QString WorkspaceScreen::findings_text() const {
    if (!analysis_) {
        return {};
    }
    const WorkspaceAnalysis& a = *analysis_;
    const double reachable_percent =
        a.workspace.evaluated > 0 ? 100.0 * static_cast<double>(a.workspace.reachable) / a.workspace.evaluated
                                  : 0.0;
    const QString foot =
        a.side == kinematics::FootSide::kLeft
            ? tr("For a left foot: the movements and the clinical range are the left foot's.")
            : tr("For a right foot: the movements and the clinical range are the right foot's.");
    return foot + QStringLiteral("<br><br>") +
           tr("%1 of %2 orientations on a %3-per-axis grid over ±90° are reachable (%4 %).")
               .arg(a.workspace.reachable)
               .arg(a.workspace.evaluated)
               .arg(a.workspace.samples)
               .arg(reachable_percent, 0, 'f', 1) +
           QStringLiteral("<br><br>") + axes_text(a) + QStringLiteral("<br><br>") + coverage_text(a) +
           QStringLiteral("<br><br>") + margin_text(a);
}

}  // namespace talus::ui
