#pragma once
// Who is using the console: on a database with accounts nobody works until someone logs in (the lock
// screen covers the screens from the start), the user is shown in the status bar, and the console locks
// after the idle time set in Settings (0: never). On a database without accounts the console works as
// before, and says so. Opening another database logs out. Every 30 s the user is read again from the
// database: an account disabled there (on any console) is logged out here and the console locks, saying
// why; a role changed there is the role here from then on.
//
// Nothing locks while the device can move (a run plays, a jog, a homing move): the lock would cover the run,
// its Stop and its Pain button. The idle time counts again from when the device stops, and a user disabled
// during a run is logged out once it has ended.
#include <optional>

#include <QObject>

#include "login/idle_watch.hpp"
#include "talus/clinic/clinic.hpp"
#include "talus/clinic/run_service.hpp"
#include "talus/sessions/user_account.hpp"

class QLabel;
class QTimer;

namespace talus::ui {

class LockScreen;

inline constexpr int kDefaultLockAfterMinutes = 10;

class ConsoleSession : public QObject {
    Q_OBJECT
  public:
    /// `covered` holds `screens` and gets the lock screen on top; `status` shows who is logged in.
    ConsoleSession(clinic::Clinic& clinic, clinic::RunService& runs, QWidget* covered, QWidget* screens,
                   QLabel* status, int lock_after_minutes, QObject* parent = nullptr);

    const std::optional<sessions::UserAccount>& user() const { return user_; }
    /// Someone logged in outside the lock screen (the first admin, just created).
    void set_user(const sessions::UserAccount& user);
    void set_lock_after_minutes(int minutes);
    /// For tests: the idle time in milliseconds (Settings speak in minutes).
    void set_lock_after_ms(int milliseconds);
    /// Whether the database has accounts (then the console needs a login).
    bool accounts_required() const;
    /// Locks for the user logged in; nothing while the device can move (see above).
    void lock();
    bool locked() const;
    /// Reads the logged-in user again from the database (see above); the timer calls it every 30 s.
    void recheck_user();
    LockScreen* lock_screen() const { return lock_screen_; }
    IdleWatch& idle_watch() { return idle_; }
    /// Words the status line again (the language changed).
    void retranslate();

  signals:
    void user_changed();

  private:
    /// The database changed: nobody is logged in to it yet.
    void database_opened();
    /// A run or a homing move ended: the idle time counts from now, and a user disabled meanwhile goes.
    void device_came_to_rest();
    void unlock(const sessions::UserAccount& user);

    clinic::Clinic& clinic_;
    clinic::RunService& runs_;
    QWidget* screens_;
    QLabel* status_;
    LockScreen* lock_screen_;
    IdleWatch idle_;
    QTimer* recheck_;
    std::optional<sessions::UserAccount> user_;
};

}  // namespace talus::ui
