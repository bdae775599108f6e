#include "patients/patient_table_model.hpp"

namespace talus::ui {

PatientTableModel::PatientTableModel(QObject* parent) : QAbstractTableModel(parent) {}

void PatientTableModel::set_patients(std::vector<sessions::Patient> patients) {
    beginResetModel();
    patients_ = std::move(patients);
    endResetModel();
}

void PatientTableModel::retranslate() {
    emit headerDataChanged(Qt::Horizontal, 0, kColumnCount - 1);
    if (rowCount() > 0) {
        emit dataChanged(index(0, kInjuredSide), index(rowCount() - 1, kInjuredSide),
                         {Qt::DisplayRole, Qt::ToolTipRole});
    }
}

int PatientTableModel::row_of(std::int64_t patient_id) const {
    for (std::size_t row = 0; row < patients_.size(); ++row) {
        if (patients_[row].id == patient_id) {
            return static_cast<int>(row);
        }
    }
    return -1;
}

int PatientTableModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : static_cast<int>(patients_.size());
}

int PatientTableModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : kColumnCount;
}

QVariant PatientTableModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() >= rowCount()) {
        return {};
    }
    const sessions::Patient& item = patient(index.row());
    if (role == kPatientIdRole) {
        return QVariant::fromValue<qlonglong>(item.id);
    }
    if (role != Qt::DisplayRole && role != Qt::ToolTipRole) {
        return {};
    }
    switch (index.column()) {
        case kCode:
            return QString::fromStdString(item.code);
        case kName:
            return QString::fromStdString(item.name);
        case kBirthYear:
            return item.birth_year ? QVariant(*item.birth_year) : QVariant(QString());
        case kSport:
            return QString::fromStdString(item.sport);
        case kInjuredSide:
            return side_label(item.injured_side);
        default:
            return {};
    }
}

QVariant PatientTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole) {
        return {};
    }
    switch (section) {
        case kCode:
            return tr("Code");
        case kName:
            return tr("Name");
        case kBirthYear:
            return tr("Born");
        case kSport:
            return tr("Sport");
        case kInjuredSide:
            return tr("Injured side");
        default:
            return {};
    }
}

QString side_label(const std::optional<sessions::Side>& side) {
    if (!side) {
        return {};
    }
    return *side == sessions::Side::kLeft ? PatientTableModel::tr("left") : PatientTableModel::tr("right");
}

}  // namespace talus::ui
