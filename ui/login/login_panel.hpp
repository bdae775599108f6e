#pragma once
// Name and password, Enter submits: a login for the console's start, and the unlock of its lock screen
// (the name then fixed to the user who was locked out). Failures are counted and slowed down by
// clinic::Accounts, so the wait after repeated failures holds here as in talus-cli.
#include <QWidget>

#include "talus/sessions/session_store.hpp"
#include "talus/sessions/user_account.hpp"

class QLabel;
class QLineEdit;
class QPushButton;

namespace talus::ui {

class LoginPanel : public QWidget {
    Q_OBJECT
  public:
    explicit LoginPanel(QWidget* parent = nullptr);

    /// The database logged into; null leaves the panel unable to log in (it says so).
    void set_store(sessions::SessionStore* store) { store_ = store; }
    /// Only this user may log in (the lock screen's unlock); empty lets anyone.
    void fix_name(const QString& name);
    /// Empties the password and the message, and gives the focus to the first empty field.
    void reset();
    /// Says why the console asks for a login (after reset(), which empties it).
    void show_problem(const QString& text);

    QLineEdit* name_field() const { return name_; }
    QLineEdit* password_field() const { return password_; }
    QPushButton* log_in_button() const { return log_in_; }
    QLabel* message() const { return message_; }

  signals:
    void logged_in(const talus::sessions::UserAccount& user);

  protected:
    void changeEvent(QEvent* event) override;

  private:
    void submit();
    void retranslate();

    sessions::SessionStore* store_ = nullptr;
    QLabel* name_label_;
    QLineEdit* name_;
    QLabel* password_label_;
    QLineEdit* password_;
    QPushButton* log_in_;
    QLabel* message_;
};

}  // namespace talus::ui
