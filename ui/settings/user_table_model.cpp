#include "settings/user_table_model.hpp"

#include <QDateTime>
#include <QLocale>

namespace talus::ui {

namespace {

/// The store's UTC time as the clinic's local date; the text as stored when it is not one.
QString local_date(const QString& utc) {
    const QDateTime time = QDateTime::fromString(utc, Qt::ISODate);
    return time.isValid() ? QLocale().toString(time.toLocalTime().date(), QLocale::ShortFormat) : utc;
}

}  // namespace

QString role_label(sessions::UserRole role) {
    return role == sessions::UserRole::kAdmin ? UserTableModel::tr("admin") : UserTableModel::tr("therapist");
}

UserTableModel::UserTableModel(QObject* parent) : QAbstractTableModel(parent) {}

void UserTableModel::set_users(const std::vector<sessions::UserAccount>& users) {
    beginResetModel();
    rows_.clear();
    for (const sessions::UserAccount& user : users) {
        rows_.push_back({user.id, QString::fromStdString(user.name), user.role,
                         QString::fromStdString(user.created_at), user.failed_logins,
                         QString::fromStdString(user.disabled_at.value_or(std::string()))});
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
        case kSince:
            return local_date(row.created_at);
        case kFailedLogins:
            return row.failed_logins;
        case kAccess:
            return row.disabled_at.isEmpty() ? tr("may log in")
                                             : tr("disabled since %1").arg(local_date(row.disabled_at));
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
        case kAccess:
            return tr("Access");
        default:
            return {};
    }
}

}  // namespace talus::ui
