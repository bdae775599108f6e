#pragma once
// The database's user accounts as a table (name, role, since when, failed logins in a row, whether the
// account may log in) for the Settings
// screen's accounts section; filled from the store, never edited in place. No password hash leaves the
// store's value: the model keeps what it shows.
#include <cstdint>
#include <optional>
#include <vector>

#include <QAbstractTableModel>

#include "talus/sessions/user_account.hpp"

namespace talus::ui {

class UserTableModel : public QAbstractTableModel {
    Q_OBJECT
  public:
    enum Column { kName, kRole, kSince, kFailedLogins, kAccess, kColumnCount };

    explicit UserTableModel(QObject* parent = nullptr);

    void set_users(const std::vector<sessions::UserAccount>& users);
    /// The language changed: headers and roles are worded again.
    void retranslate();
    /// The row of a user id, or -1.
    int row_of(std::int64_t user_id) const;
    std::int64_t user_id(int row) const { return rows_.at(static_cast<std::size_t>(row)).id; }
    const QString& user_name(int row) const { return rows_.at(static_cast<std::size_t>(row)).name; }
    sessions::UserRole user_role(int row) const { return rows_.at(static_cast<std::size_t>(row)).role; }
    bool may_log_in(int row) const { return rows_.at(static_cast<std::size_t>(row)).disabled_at.isEmpty(); }

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

  private:
    struct Row {
        std::int64_t id = 0;
        QString name;
        sessions::UserRole role = sessions::UserRole::kTherapist;
        QString created_at;
        int failed_logins = 0;
        QString disabled_at;  // empty while the account may log in
    };
    std::vector<Row> rows_;
};

/// "therapist" or "admin" in the console's language.
QString role_label(sessions::UserRole role);

}  // namespace talus::ui
