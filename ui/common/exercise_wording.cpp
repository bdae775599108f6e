#include "common/exercise_wording.hpp"

#include <algorithm>
#include <cmath>

#include <QCoreApplication>

#include "common/clinical_labels.hpp"
#include "talus/kinematics/pose.hpp"

namespace talus::ui {

namespace {

// lupdate files free-function tr() calls under the enclosing namespace, so that is the context the .ts
// files hold these messages in; looking them up anywhere else leaves them in English.
QString tr(const char* text) {
    return QCoreApplication::translate("talus::ui", text);
}

QString degrees_text(double value_deg) {
    return QStringLiteral("%1°").arg(value_deg, 0, 'g', 4);
}

}  // namespace

QString movement_label(sessions::Movement movement) {
    switch (movement) {
        case sessions::Movement::kDorsiflexion:
            return tr("Dorsiflexion / plantarflexion");
        case sessions::Movement::kEversion:
            return tr("Eversion / inversion");
        case sessions::Movement::kAbduction:
            return tr("Abduction / adduction");
        case sessions::Movement::kCircumduction:
            return tr("Circumduction");
        case sessions::Movement::kKeyframes:
            return tr("Poses placed by hand");
    }
    return {};
}

QString angle_in_words(int axis, double angle_deg) {
    if (std::abs(angle_deg) < 1e-9) {
        return tr("neutral");
    }
    const bool positive = angle_deg > 0.0;
    QString word;
    switch (axis) {
        case kinematics::kPsi:
            word = positive ? tr("abduction") : tr("adduction");
            break;
        case kinematics::kTheta:
            word = positive ? tr("dorsiflexion") : tr("plantarflexion");
            break;
        case kinematics::kPhi:
            word = positive ? tr("eversion") : tr("inversion");
            break;
        default:
            return degrees_text(angle_deg);
    }
    return QStringLiteral("%1 %2").arg(degrees_text(std::abs(angle_deg)), word);
}

QString profile_label(sessions::MotionProfile profile) {
    switch (profile) {
        case sessions::MotionProfile::kMinimumJerk:
            return tr("Minimum jerk (smoothest)");
        case sessions::MotionProfile::kCosine:
            return tr("Cosine");
        case sessions::MotionProfile::kTrapezoid:
            return tr("Trapezoid (constant acceleration)");
    }
    return {};
}

QString exercise_summary(const sessions::Exercise& exercise) {
    const QString repetitions =
        tr("%1 × at %2/s").arg(exercise.repetitions).arg(degrees_text(exercise.speed_deg_s));
    switch (exercise.movement) {
        case sessions::Movement::kCircumduction:
            return tr("%1: dorsiflexion %2 to %3, eversion %4 to %5, %6")
                .arg(movement_label(exercise.movement), degrees_text(exercise.dorsiflexion_range.from_deg),
                     degrees_text(exercise.dorsiflexion_range.to_deg),
                     degrees_text(exercise.eversion_range.from_deg),
                     degrees_text(exercise.eversion_range.to_deg), repetitions);
        case sessions::Movement::kKeyframes:
            return tr("%1: %2 poses, %3 ×")
                .arg(movement_label(exercise.movement))
                .arg(exercise.keyframes.size())
                .arg(exercise.repetitions);
        default: {
            const int axis = sessions::movement_axis(exercise.movement);
            return QStringLiteral("%1: %2 → %3, %4")
                .arg(movement_label(exercise.movement), angle_in_words(axis, exercise.from_deg),
                     angle_in_words(axis, exercise.to_deg), repetitions);
        }
    }
}

QString limit_label(sessions::Limit limit) {
    switch (limit) {
        case sessions::Limit::kNotFinite:
            return tr("Pose not a number");
        case sessions::Limit::kStrokeMin:
            return tr("Leg too short (stroke minimum)");
        case sessions::Limit::kStrokeMax:
            return tr("Leg too long (stroke maximum)");
        case sessions::Limit::kUniversalJoint:
            return tr("Base joint bent too far");
        case sessions::Limit::kSphericalJoint:
            return tr("Platform joint bent too far");
        case sessions::Limit::kActuatorSpeed:
            return tr("Actuator too fast");
        case sessions::Limit::kActuatorForce:
            return tr("Actuator overloaded");
        case sessions::Limit::kAnkleShift:
            return tr("Ankle pulled off its axis");
        case sessions::Limit::kConditionNumber:
            return tr("Too close to a singular pose");
        case sessions::Limit::kClinicalRange:
            return tr("Outside the device's clinical range");
        case sessions::Limit::kPatientRange:
            return tr("Outside the patient's pain-free range");
    }
    return {};
}

QString violation_excess(const sessions::Violation& violation) {
    const double excess = std::abs(violation.value - violation.bound);
    if (violation.unit == "m") {
        return QStringLiteral("%1 mm").arg(excess * 1000.0, 0, 'f', 1);
    }
    if (violation.unit == "m/s") {
        return QStringLiteral("%1 mm/s").arg(excess * 1000.0, 0, 'f', 1);
    }
    if (violation.unit == "deg") {
        return QStringLiteral("%1°").arg(excess, 0, 'f', 1);
    }
    if (violation.unit == "N") {
        return QStringLiteral("%1 N").arg(excess, 0, 'f', 0);
    }
    return QString::number(excess, 'g', 3);
}

QString violation_sentence(const sessions::Violation& violation) {
    const int leg = violation.leg + 1;
    const auto mm = [](double metres) { return QString::number(metres * 1000.0, 'f', 1); };
    const auto degrees = [](double value) { return QString::number(value, 'f', 1); };
    switch (violation.limit) {
        case sessions::Limit::kNotFinite:
            return tr("A pose of the plan is not a number (NaN or infinite).");
        case sessions::Limit::kStrokeMin:
            return tr("Leg %1 would be %2 mm long; its stroke starts at %3 mm.")
                .arg(leg)
                .arg(mm(violation.value), mm(violation.bound));
        case sessions::Limit::kStrokeMax:
            return tr("Leg %1 would be %2 mm long; its stroke ends at %3 mm.")
                .arg(leg)
                .arg(mm(violation.value), mm(violation.bound));
        case sessions::Limit::kUniversalJoint:
            return tr("The base joint of leg %1 would bend %2°; it allows %3°.")
                .arg(leg)
                .arg(degrees(violation.value), degrees(violation.bound));
        case sessions::Limit::kSphericalJoint:
            return tr("The platform joint of leg %1 would bend %2°; it allows %3°.")
                .arg(leg)
                .arg(degrees(violation.value), degrees(violation.bound));
        case sessions::Limit::kActuatorSpeed:
            return tr("Leg %1 would move at %2 mm/s; the actuators allow %3 mm/s.")
                .arg(leg)
                .arg(mm(violation.value), mm(violation.bound));
        case sessions::Limit::kActuatorForce:
            return tr("Actuator %1 would have to push or pull %2 N to move and hold the foot here; it is "
                      "rated for "
                      "%3 N.")
                .arg(leg)
                .arg(QString::number(violation.value, 'f', 0), QString::number(violation.bound, 'f', 0));
        case sessions::Limit::kAnkleShift:
            return tr("The foot would be carried %1 cm away from where the ankle's axis is at rest; the "
                      "strap and the shank can take %2 cm.")
                .arg(QString::number(violation.value * 100.0, 'f', 1),
                     QString::number(violation.bound * 100.0, 'f', 1));
        case sessions::Limit::kConditionNumber:
            // The number itself is the engineer's (violation_engineering): it says nothing to a clinician.
            return tr(
                "The platform would come too close to a position where the actuators lose control of "
                "its movement, and could not hold the foot steadily there.");
        case sessions::Limit::kClinicalRange:
            return tr("The plan reaches %1; the device's clinical range stops at %2.")
                .arg(angle_in_words(violation.axis, violation.value),
                     angle_in_words(violation.axis, violation.bound));
        case sessions::Limit::kPatientRange:
            return tr("The plan reaches %1; the patient's pain-free range stops at %2.")
                .arg(angle_in_words(violation.axis, violation.value),
                     angle_in_words(violation.axis, violation.bound));
    }
    return {};
}

QString suggestion_in_words(const sessions::Suggestion& suggestion) {
    // Said with the names the composer's form uses, never the plan file's.
    using sessions::PlanSetting;
    const sessions::PlanField& field = suggestion.field;
    const auto number = [](double value) { return QString::number(value, 'g', 4); };
    const int exercise = field.exercise + 1;
    const int pose = field.index + 1;
    QString what;
    QString unit = QStringLiteral("°");
    switch (field.setting) {
        case PlanSetting::kTransitionSpeed:
            return tr("Set the glide speed between exercises from %1°/s to %2°/s.")
                .arg(number(suggestion.current), number(suggestion.suggested));
        case PlanSetting::kTo:
            what = tr("“To” of exercise %1").arg(exercise);
            break;
        case PlanSetting::kFrom:
            what = tr("“From” of exercise %1").arg(exercise);
            break;
        case PlanSetting::kSpeed:
            what = tr("the peak speed of exercise %1").arg(exercise);
            unit = QStringLiteral("°/s");
            break;
        case PlanSetting::kDorsiflexionRange:
        case PlanSetting::kEversionRange:
            if (suggestion.scale != 1.0) {
                return tr("Shrink both ranges of exercise %1 towards neutral to %2 % of their size.")
                    .arg(exercise)
                    .arg(std::lround(suggestion.scale * 100.0));
            }
            what = (field.setting == PlanSetting::kDorsiflexionRange
                        ? (field.index == 0 ? tr("the lower end of the dorsiflexion range of exercise %1")
                                            : tr("the upper end of the dorsiflexion range of exercise %1"))
                        : (field.index == 0 ? tr("the lower end of the eversion range of exercise %1")
                                            : tr("the upper end of the eversion range of exercise %1")))
                       .arg(exercise);
            break;
        case PlanSetting::kKeyframeTime:
            if (suggestion.scale != 1.0) {
                return tr("Slow the poses of exercise %1 down: stretch their times by %2 % (the last one "
                          "from "
                          "%3 s to %4 s).")
                    .arg(exercise)
                    .arg(std::lround((suggestion.scale - 1.0) * 100.0))
                    .arg(number(suggestion.current), number(suggestion.suggested));
            }
            what = tr("the time of pose %1 of exercise %2").arg(pose).arg(exercise);
            unit = QStringLiteral(" s");
            break;
        case PlanSetting::kKeyframeAngle:
            if (suggestion.scale != 1.0) {
                return tr("Move pose %1 of exercise %2 towards neutral, to %3 % of its angles.")
                    .arg(pose)
                    .arg(exercise)
                    .arg(std::lround(suggestion.scale * 100.0));
            }
            what = tr("%1 of pose %2 of exercise %3")
                       .arg(field.axis >= 0 && field.axis < 3
                                ? movement_name(static_cast<kinematics::Axis>(field.axis)).toLower()
                                : tr("angle"),
                            QString::number(pose))
                       .arg(exercise);
            break;
    }
    return tr("Set %1 from %2 to %3.")
        .arg(what, number(suggestion.current) + unit, number(suggestion.suggested) + unit);
}

QString violation_engineering(const sessions::Violation& violation) {
    if (violation.limit == sessions::Limit::kConditionNumber) {
        return tr("Condition number of the orientation Jacobian: %1 (the bound is %2).")
            .arg(QString::number(violation.value, 'g', 3), QString::number(violation.bound, 'g', 3));
    }
    return tr("Worst value %1 %3, bound %2 %3.")
        .arg(QString::number(violation.value, 'g', 6), QString::number(violation.bound, 'g', 6),
             QString::fromStdString(violation.unit))
        .trimmed();
}

QString violation_details(const sessions::Violation& violation, bool engineering) {
    QString where = tr("exercise %1").arg(violation.exercise_index + 1);
    if (violation.repetition >= 0) {
        where += tr(", repetition %1").arg(violation.repetition + 1);
    }
    where += tr(", %1 to %2").arg(clock_text(violation.start_s), clock_text(violation.end_s));
    // How far, where a clinician reads it (millimetres, degrees, newtons); a plain number is not said here.
    const QString excess =
        violation.unit.empty()
            ? QString()
            : tr("Beyond the limit by %1.").arg(violation_excess(violation)).toHtmlEscaped() +
                  QStringLiteral("<br>");
    QString text = QStringLiteral("<b>%1</b> (%2)<br>%3%4")
                       .arg(limit_label(violation.limit).toHtmlEscaped(), where.toHtmlEscaped(), excess,
                            violation_sentence(violation).toHtmlEscaped());
    if (violation.suggestion) {
        text += QStringLiteral("<br><b>%1</b> %2")
                    .arg(tr("Suggested fix:").toHtmlEscaped(),
                         suggestion_in_words(*violation.suggestion).toHtmlEscaped());
    } else {
        text += QStringLiteral("<br>%1").arg(
            tr("No single setting fixes this one: change the exercise by hand.").toHtmlEscaped());
    }
    if (engineering) {
        text += QStringLiteral("<br><span style='color:#555555'>%1</span>")
                    .arg(violation_engineering(violation).toHtmlEscaped());
    }
    return text;
}

QString clock_text(double seconds) {
    const long whole = std::lround(std::max(0.0, seconds));
    return QStringLiteral("%1:%2").arg(whole / 60).arg(whole % 60, 2, 10, QLatin1Char('0'));
}

}  // namespace talus::ui
