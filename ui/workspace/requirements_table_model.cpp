#include "workspace/requirements_table_model.hpp"

#include <QBrush>
#include <QColor>

#include "common/clinical_labels.hpp"

namespace talus::ui {

namespace {

/// The direction a row's name ends with ("range_dorsiflexion", "mobilisation_inversion") as the axis and
/// the sense of the pose convention; axis -1 for a name that has none.
struct Direction {
    kinematics::Axis axis;
    int sign;
};
std::optional<Direction> direction_of(const std::string& name) {
    const std::pair<const char*, Direction> directions[] = {
        {"dorsiflexion", {kinematics::kTheta, +1}}, {"plantarflexion", {kinematics::kTheta, -1}},
        {"abduction", {kinematics::kPsi, +1}},      {"adduction", {kinematics::kPsi, -1}},
        {"eversion", {kinematics::kPhi, +1}},       {"inversion", {kinematics::kPhi, -1}},
    };
    for (const auto& [word, direction] : directions) {
        const std::string suffix = std::string("_") + word;
        if (name.size() > suffix.size() &&
            name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0) {
            return direction;
        }
    }
    return std::nullopt;
}

QString direction_name(const Direction& direction) {
    return direction_movement(direction.axis, direction.sign);
}

bool starts_with(const std::string& text, const char* prefix) {
    return text.rfind(prefix, 0) == 0;
}

}  // namespace

RequirementsTableModel::RequirementsTableModel(QObject* parent) : QAbstractTableModel(parent) {}

void RequirementsTableModel::set_report(kinematics::RequirementsReport report) {
    beginResetModel();
    report_ = std::move(report);
    endResetModel();
}

void RequirementsTableModel::retranslate() {
    emit headerDataChanged(Qt::Horizontal, 0, kColumnCount - 1);
    if (rowCount() > 0) {
        emit dataChanged(index(0, 0), index(rowCount() - 1, kColumnCount - 1),
                         {Qt::DisplayRole, Qt::ToolTipRole});
    }
}

int RequirementsTableModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : static_cast<int>(report_.rows.size());
}

int RequirementsTableModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : kColumnCount;
}

QVariant RequirementsTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole) {
        return {};
    }
    switch (section) {
        case kRequirement:
            return tr("Requirement");
        case kMeasured:
            return tr("Measured");
        case kBound:
            return tr("Bound");
        case kMet:
            return tr("Met");
        case kHow:
            return tr("How it was computed");
        default:
            return {};
    }
}

QString RequirementsTableModel::value_text(const std::optional<double>& value, const std::string& unit) {
    if (!value) {
        return tr("unknown");
    }
    if (unit == "deg") {
        return QStringLiteral("%1°").arg(*value, 0, 'f', 1);
    }
    if (unit == "N") {
        return QStringLiteral("%1 N").arg(*value, 0, 'f', 0);
    }
    if (unit == "kg") {
        return QStringLiteral("%1 kg").arg(*value, 0, 'f', 2);
    }
    if (unit == "cm") {
        return QStringLiteral("%1 cm").arg(*value, 0, 'f', 1);
    }
    if (unit == "poses unreachable") {
        return tr("%n out of reach", "poses of the range", static_cast<int>(*value));
    }
    return QString::number(*value, 'g', 4);
}

QString RequirementsTableModel::requirement_text(const kinematics::RequirementRow& row) const {
    const std::optional<Direction> direction = direction_of(row.name);
    if (starts_with(row.name, "range_") && direction) {
        return row.bound ? tr("Reach %1").arg(describe_angle(direction->axis, *row.bound))
                         : tr("Reach the end of %1").arg(direction_name(*direction).toLower());
    }
    if (row.name == "range_all_combinations") {
        return tr("Reach every combination of the clinical range");
    }
    if (row.name == "mass") {
        return tr("Weigh at most %1").arg(value_text(row.bound, row.unit));
    }
    if (row.name == "support") {
        return tr("Carry the foot's load anywhere on the plate, at every pose");
    }
    if (starts_with(row.name, "mobilisation_") && direction) {
        return tr("Move the ankle into %1 against its resistance").arg(direction_name(*direction).toLower());
    }
    if (row.name == "ankle_shift") {
        return tr("Keep the ankle near its own axis (not the paper's)");
    }
    return QString::fromStdString(row.requirement);  // a row this console does not know yet: the core's words
}

QString RequirementsTableModel::how_text(const kinematics::RequirementRow& row) const {
    const double grid = report_.options.range_grid_step_deg;
    const double walk = report_.options.direction_step_deg;
    const std::optional<Direction> direction = direction_of(row.name);
    if (starts_with(row.name, "range_") && direction) {
        return tr("That movement alone, from neutral in %1° steps, for either foot").arg(walk);
    }
    if (row.name == "range_all_combinations") {
        return tr("Every combination on a %1° grid, for either foot").arg(grid);
    }
    if (row.name == "mass") {
        return row.measured ? tr("The sum of the profile's component masses")
                            : tr("Unknown: the profile gives no component masses, and a mass is never "
                                 "estimated");
    }
    if (row.name == "support") {
        return tr("Statics at every pose on a %1° grid, the load straight down at each corner of the plate")
            .arg(grid);
    }
    if (starts_with(row.name, "mobilisation_")) {
        return tr("Statics from neutral to the end of the range every %1°, the ankle resisting with the "
                  "paper's 20 N or its passive stiffness, whichever is larger")
            .arg(walk);
    }
    if (row.name == "ankle_shift") {
        return tr("Where the platform carries the ankle's axis at every pose on a %1° grid").arg(grid);
    }
    return QString::fromStdString(row.how);
}

QVariant RequirementsTableModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() >= rowCount()) {
        return {};
    }
    const kinematics::RequirementRow& row = report_.rows[static_cast<std::size_t>(index.row())];
    if (role == Qt::ToolTipRole) {
        // The engineer's account, in the core's words: the grid, the load, where the worst case was found.
        QString text = QString::fromStdString(row.requirement) + QStringLiteral("\n\n") +
                       QString::fromStdString(row.how);
        if (!row.where.empty()) {
            text += QStringLiteral("\n\n") + QString::fromStdString(row.where);
        }
        return text;
    }
    if (role == Qt::ForegroundRole && index.column() == kMet) {
        if (!row.met) {
            return QBrush(QColor(0x8a, 0x5a, 0x00));
        }
        return QBrush(*row.met ? QColor(0x1b, 0x5e, 0x20) : QColor(0xb0, 0x00, 0x20));
    }
    if (role != Qt::DisplayRole) {
        return {};
    }
    switch (index.column()) {
        case kRequirement:
            return requirement_text(row);
        case kMeasured:
            return value_text(row.measured, row.unit);
        case kBound:
            return row.bound ? value_text(row.bound, row.unit) : tr("none given");
        case kMet:
            return !row.met ? tr("unknown") : *row.met ? tr("yes") : tr("no");
        case kHow:
            return how_text(row);
        default:
            return {};
    }
}

}  // namespace talus::ui
