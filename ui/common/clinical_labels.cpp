#include "common/clinical_labels.hpp"

#include <cmath>

#include <QCoreApplication>

namespace talus::ui {

// A translation context of its own, declared so that lupdate finds these words too.
struct ClinicalLabels {
    Q_DECLARE_TR_FUNCTIONS(talus::ui::ClinicalLabels)
};

QString movement_name(kinematics::Axis axis) {
    switch (axis) {
        case kinematics::kPsi:
            return ClinicalLabels::tr("Abduction / adduction");
        case kinematics::kTheta:
            return ClinicalLabels::tr("Dorsiflexion / plantarflexion");
        case kinematics::kPhi:
            return ClinicalLabels::tr("Eversion / inversion");
    }
    return {};
}

QString positive_movement(kinematics::Axis axis) {
    switch (axis) {
        case kinematics::kPsi:
            return ClinicalLabels::tr("Abduction");
        case kinematics::kTheta:
            return ClinicalLabels::tr("Dorsiflexion");
        case kinematics::kPhi:
            return ClinicalLabels::tr("Eversion");
    }
    return {};
}

QString negative_movement(kinematics::Axis axis) {
    switch (axis) {
        case kinematics::kPsi:
            return ClinicalLabels::tr("Adduction");
        case kinematics::kTheta:
            return ClinicalLabels::tr("Plantarflexion");
        case kinematics::kPhi:
            return ClinicalLabels::tr("Inversion");
    }
    return {};
}

QString describe_angle(kinematics::Axis axis, double angle_deg) {
    if (std::abs(angle_deg) < 0.05) {
        return ClinicalLabels::tr("0.0° (neutral)");
    }
    const QString movement = angle_deg > 0 ? positive_movement(axis) : negative_movement(axis);
    return ClinicalLabels::tr("%1° %2").arg(std::abs(angle_deg), 0, 'f', 1).arg(movement.toLower());
}

QString direction_movement(kinematics::Axis axis, int sign) {
    return sign > 0 ? positive_movement(axis) : negative_movement(axis);
}

QString describe_pose(const kinematics::Angles& clinical_deg) {
    return QStringLiteral("%1 · %2 · %3")
        .arg(describe_angle(kinematics::kTheta, clinical_deg.y()),
             describe_angle(kinematics::kPhi, clinical_deg.z()),
             describe_angle(kinematics::kPsi, clinical_deg.x()));
}

QString describe_range(double min_deg, double max_deg) {
    return ClinicalLabels::tr("%1° to %2°").arg(min_deg, 0, 'f', 0).arg(max_deg, 0, 'f', 0);
}

QString describe_violation(const kinematics::PoseViolation& violation) {
    const int leg = violation.leg + 1;
    switch (violation.limit) {
        case kinematics::PoseLimit::kNotFinite:
            return ClinicalLabels::tr("The pose is not a number (NaN or infinite angle).");
        case kinematics::PoseLimit::kStrokeMin:
            return ClinicalLabels::tr(
                       "Leg %1 would be %2 mm long, %3 mm shorter than its shortest stroke (%4 mm).")
                .arg(leg)
                .arg(violation.value * 1000.0, 0, 'f', 1)
                .arg((violation.bound - violation.value) * 1000.0, 0, 'f', 1)
                .arg(violation.bound * 1000.0, 0, 'f', 1);
        case kinematics::PoseLimit::kStrokeMax:
            return ClinicalLabels::tr("Leg %1 would be %2 mm long, %3 mm beyond its longest stroke (%4 mm).")
                .arg(leg)
                .arg(violation.value * 1000.0, 0, 'f', 1)
                .arg((violation.value - violation.bound) * 1000.0, 0, 'f', 1)
                .arg(violation.bound * 1000.0, 0, 'f', 1);
        case kinematics::PoseLimit::kUniversalJoint:
            return ClinicalLabels::tr("The base joint of leg %1 would bend %2°, beyond its limit of %3°.")
                .arg(leg)
                .arg(violation.value, 0, 'f', 1)
                .arg(violation.bound, 0, 'f', 1);
        case kinematics::PoseLimit::kSphericalJoint:
            return ClinicalLabels::tr("The platform joint of leg %1 would bend %2°, beyond its limit of %3°.")
                .arg(leg)
                .arg(violation.value, 0, 'f', 1)
                .arg(violation.bound, 0, 'f', 1);
    }
    return QString::fromStdString(kinematics::describe(violation));
}

}  // namespace talus::ui
