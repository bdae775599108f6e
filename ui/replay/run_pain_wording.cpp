#include "replay/run_pain_wording.hpp"

#include <QCoreApplication>

#include "common/clinical_labels.hpp"
#include "common/exercise_wording.hpp"
#include "common/run_wording.hpp"

namespace talus::ui {

namespace {

// lupdate files free-function tr() calls under the enclosing namespace, so that is the context the .ts
// files hold these messages in.
QString tr(const char* text) {
    return QCoreApplication::translate("talus::ui", text);
}

QString rating_text(const std::optional<int>& rating) {
    return rating ? tr("%1/10").arg(*rating) : tr("not recorded");
}

QString press_text(const sessions::PainEvent& event, const std::optional<int>& stop_rule) {
    const kinematics::Angles& where = event.measured_deg ? *event.measured_deg : event.commanded_deg;
    const QString pose = event.measured_deg ? tr("%1 (measured)").arg(describe_pose(where))
                                            : tr("%1 (commanded)").arg(describe_pose(where));
    if (!event.rating) {
        return tr("Pain button at %1, at %2; no rating recorded.").arg(clock_text(event.t_s), pose);
    }
    if (sessions::pain_reaches_stop_rule(*event.rating, stop_rule)) {
        return tr("Pain button at %1, at %2; rated %3/10, which reached the stop rule (%4/10).")
            .arg(clock_text(event.t_s), pose)
            .arg(*event.rating)
            .arg(*stop_rule);
    }
    return tr("Pain button at %1, at %2; rated %3/10.").arg(clock_text(event.t_s), pose).arg(*event.rating);
}

}  // namespace

QStringList run_pain_lines(const sessions::RunSummary& summary) {
    QStringList lines;
    lines << tr("Pain before the run: %1; after it: %2.")
                 .arg(rating_text(summary.pain.ratings.before), rating_text(summary.pain.ratings.after));
    if (summary.pain.events.empty()) {
        lines << tr("The Pain button was not pressed.");
    }
    for (const sessions::PainEvent& event : summary.pain.events) {
        lines << press_text(event, summary.pain_stop_rule);
    }
    if (summary.pain_stop_rule) {
        lines << tr("The patient's stop rule: stop the session at %1/10.").arg(*summary.pain_stop_rule);
    }
    return lines;
}

QString assessment_in_force_text(const sessions::RunSummary& summary) {
    if (!summary.assessment_in_force) {
        return tr(
            "No range-of-motion assessment was recorded before this run: its plan was checked against "
            "the device's clinical range only.");
    }
    const sessions::RomAssessment& assessment = *summary.assessment_in_force;
    const QString source = assessment.origin.source == sessions::AssessmentSource::kDevice
                               ? tr("measured on the device")
                               : tr("entered by hand");
    return tr("Pain-free limits from the assessment of %1 (%2), the one in force when the run started.")
        .arg(iso_to_local_text(assessment.assessed_at), source);
}

}  // namespace talus::ui
