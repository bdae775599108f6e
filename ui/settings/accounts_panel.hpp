#pragma once
// The Settings screen's accounts: who may log in to this database, and their passwords. An admin adds
// users (therapists or admins), sets anyone's password, and changes another user's role or disables (and
// enables again) their account; a therapist sets their own password. A database without
// accounts offers to create its admin here, as at the start. Every change goes through clinic::Accounts
// (its rules, its hashing) and is in the audit trail; a refusal says why and changes nothing.
#include <QGroupBox>

#include "common/wording.hpp"
#include "talus/sessions/session_store.hpp"

class QComboBox;
class QFormLayout;
class QLabel;
class QLineEdit;
class QPushButton;
class QStackedWidget;
class QTableView;

namespace talus::clinic {
class Clinic;
}

namespace talus::ui {

class ConsoleSession;
class FirstAdminPanel;
class UserTableModel;

class AccountsPanel : public QGroupBox {
    Q_OBJECT
  public:
    AccountsPanel(clinic::Clinic& clinic, ConsoleSession& session, QWidget* parent = nullptr);

    /// Reads the users again and shows what the logged-in user may do.
    void refresh();

    QTableView* user_table() const { return table_; }
    UserTableModel* user_model() const { return model_; }
    FirstAdminPanel* first_admin_panel() const { return first_admin_; }
    QLineEdit* new_user_name() const { return new_name_; }
    QComboBox* new_user_role() const { return new_role_; }
    QLineEdit* new_user_password() const { return new_password_; }
    QLineEdit* new_user_password_again() const { return new_password_again_; }
    QPushButton* add_user_button() const { return add_; }
    QLineEdit* password() const { return password_; }
    QLineEdit* password_again() const { return password_again_; }
    QPushButton* set_password_button() const { return set_password_; }
    /// An admin's, for the selected user: "Disable account" / "Enable account", "Give admin rights" /
    /// "Remove admin rights" (disabled for the admin's own account, which another admin changes).
    QPushButton* access_button() const { return access_; }
    QPushButton* role_button() const { return role_; }
    QLabel* message() const { return message_; }

  protected:
    void changeEvent(QEvent* event) override;

  private:
    QWidget* build_managed_page();
    void retranslate();
    void add_user();
    void set_password();
    /// The selected row, when a database is open, someone is logged in and `button` may act; -1 otherwise.
    int row_to_change(const QPushButton* button) const;
    /// The selected user's account: may they log in, which role.
    void toggle_access();
    void toggle_role();
    /// Reads the users again, keeping the selection on `user_id`.
    void show_users(sessions::SessionStore& store, std::int64_t user_id);
    /// The selected row, or -1.
    int selected_row() const;
    /// The selected user's name, or empty.
    QString selected_name() const;
    /// Shows what may be done with the selection: the password of oneself, or of anyone for an admin.
    void show_selection();
    void show_message(Wording message, bool problem);

    clinic::Clinic& clinic_;
    ConsoleSession& session_;
    QStackedWidget* pages_;
    QLabel* no_database_;
    FirstAdminPanel* first_admin_;
    UserTableModel* model_;
    QTableView* table_;
    QFormLayout* form_;
    /// The form's first rows, an admin's only: adding a user.
    int add_rows_ = 0;
    QLabel* add_title_;
    QLabel* name_label_;
    QLineEdit* new_name_;
    QLabel* role_label_;
    QComboBox* new_role_;
    QLabel* new_password_label_;
    QLineEdit* new_password_;
    QLabel* new_again_label_;
    QLineEdit* new_password_again_;
    QPushButton* add_;
    QLabel* password_title_;
    QLabel* password_label_;
    QLineEdit* password_;
    QLabel* again_label_;
    QLineEdit* password_again_;
    QPushButton* set_password_;
    /// The form's last rows, an admin's only: the selected user's account.
    int account_first_row_ = 0;
    QLabel* account_title_;
    QPushButton* access_;
    QPushButton* role_;
    QLabel* therapist_note_;
    QLabel* message_;
    WordedLabel message_words_;
};

}  // namespace talus::ui
