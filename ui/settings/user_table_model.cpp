#include "settings/user_table_model.hpp"

#include <QDateTime>
#include <QLocale>

namespace talus::ui {

QString role_label(sessions::UserRole role) {
    return role == sessions::UserRole::kAdmin ? UserTableModel::tr("admin") : UserTableModel::tr("therapist");
}

UserTableModel::UserTableModel(QObject* parent) : QAbstractTableModel(parent) {}

void UserTableModel::set_users(const std::vector<sessions::UserAccount>& users) {
    beginResetModel();
    rows_.clear();
    for (const sessions::UserAccount& user : users) {
        rows_.push_back({user.id, QString::fromStdString(user.name), user.role,
                         QString::fromStdString(user.created_at), user.failed_logins});
    }
    endResetModel();
}

void UserTableModel::retranslate() {
    emit headerDataChanged(Qt::Horizontal, 0, kColumnCount - 1);
    if (rowCount() > 0) {
        emit dataChanged(index(0, 0), index(rowCount() - 1, kColumnCount - 1));
    }
}

int UserTableModel::row_of(std::int64_t user_id) const {
    for (std::size_t row = 0; row < rows_.size(); ++row) {
        if (rows_[row].id == user_id) {
            return static_cast<int>(row);
        }
    }
    return -1;
}

int UserTableModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : static_cast<int>(rows_.size());
}

int UserTableModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : kColumnCount;
}

QVariant UserTableModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() >= rowCount() || role != Qt::DisplayRole) {
        return {};
    }
    const Row& row = rows_[static_cast<std::size_t>(index.row())];
    switch (index.column()) {
        case kName:
            return row.name;
        case kRole:
            return role_label(row.role);
        case kSince: {
            // The store keeps UTC; the clinic reads its own date.
            const QDateTime created = QDateTime::fromString(row.created_at, Qt::ISODate);
            return created.isValid() ? QLocale().toString(created.toLocalTime().date(), QLocale::ShortFormat)
                                     : row.created_at;
        }
        case kFailedLogins:
            return row.failed_logins;
        default:
            return {};
    }
}

QVariant UserTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole) {
        return {};
    }
    switch (section) {
        case kName:
            return tr("User");
        case kRole:
            return tr("Role");
        case kSince:
            return tr("Since");
        case kFailedLogins:
            return tr("Failed logins");
        default:
            return {};
    }
}

}  // namespace talus::ui
