#include "login/console_session.hpp"

#include <chrono>

#include <QLabel>
#include <QTimer>

#include "login/lock_screen.hpp"
#include "login/login_panel.hpp"
#include "talus/clinic/accounts.hpp"

namespace talus::ui {

ConsoleSession::ConsoleSession(clinic::Clinic& clinic, clinic::RunService& runs, QWidget* covered,
                               QWidget* screens, QLabel* status, int lock_after_minutes, QObject* parent)
    : QObject(parent),
      clinic_(clinic),
      runs_(runs),
      screens_(screens),
      status_(status),
      lock_screen_(new LockScreen(runs, covered)),
      recheck_(new QTimer(this)) {
    status_->setObjectName(QStringLiteral("user_status"));
    set_lock_after_minutes(lock_after_minutes);
    connect(&idle_, &IdleWatch::idle, this, &ConsoleSession::lock);
    // The idle time counts again from when the device stopped: watching a run is not being away.
    for (const auto ended : {&clinic::RunService::homed, &clinic::RunService::home_failed}) {
        connect(&runs_, ended, this, &ConsoleSession::device_came_to_rest);
    }
    connect(&runs_, &clinic::RunService::finished, this, &ConsoleSession::device_came_to_rest);
    connect(lock_screen_, &LockScreen::unlocked, this, &ConsoleSession::unlock);
    connect(lock_screen_, &LockScreen::logged_out, this, [this] {
        user_.reset();
        if (clinic_.store() != nullptr) {
            clinic_.store()->set_acting_user(std::nullopt);
        }
        retranslate();
        emit user_changed();
    });
    // The clinic keeps what belongs to one user (the checklist's answers): it hears of each change.
    connect(this, &ConsoleSession::user_changed, this,
            [this] { clinic_.set_user(user_ ? std::optional<std::int64_t>(user_->id) : std::nullopt); });
    connect(&clinic_, &clinic::Clinic::database_changed, this, &ConsoleSession::database_opened);
    recheck_->setInterval(std::chrono::seconds(30));
    connect(recheck_, &QTimer::timeout, this, &ConsoleSession::recheck_user);
    recheck_->start();
    database_opened();
}

void ConsoleSession::device_came_to_rest() {
    if (user_ && !locked()) {
        idle_.start();
    }
    if (user_) {
        recheck_user();  // an account disabled during the run is logged out now
    }
}

void ConsoleSession::recheck_user() {
    sessions::SessionStore* store = clinic_.store();
    if (!user_ || store == nullptr) {
        return;
    }
    std::optional<sessions::UserAccount> now;
    try {
        now = store->user_by_name(user_->name);
    } catch (const std::exception&) {
        return;  // a server away: read again at the next tick
    }
    if (now && now->id == user_->id && now->may_log_in()) {
        if (now->role != user_->role) {
            user_ = *now;
            store->set_acting_user(*now);
            retranslate();
            emit user_changed();
        }
        return;
    }
    if (runs_.device_active()) {
        // Logging out locks the console, and nothing may cover a run that plays: the run that user started
        // is watched to its end, then they are logged out (device_came_to_rest).
        return;
    }
    const QString name = QString::fromStdString(user_->name);
    user_.reset();
    store->set_acting_user(std::nullopt);
    idle_.stop();
    screens_->setEnabled(false);
    lock_screen_->lock({}, store);
    lock_screen_->login_panel()->show_problem(
        tr("The account %1 was disabled by an admin (on this console or another), and was logged out.")
            .arg(name));
    retranslate();
    emit user_changed();
}

bool ConsoleSession::accounts_required() const {
    return clinic_.store() != nullptr && clinic_.store()->user_count() > 0;
}

void ConsoleSession::database_opened() {
    user_.reset();
    idle_.stop();
    if (accounts_required()) {
        lock_screen_->lock({}, clinic_.store());
        screens_->setEnabled(false);
    } else {
        lock_screen_->hide();
        screens_->setEnabled(true);
    }
    retranslate();
    emit user_changed();
}

void ConsoleSession::set_user(const sessions::UserAccount& user) {
    if (clinic_.store() != nullptr) {
        clinic_.store()->set_acting_user(user);
    }
    unlock(user);
}

void ConsoleSession::unlock(const sessions::UserAccount& user) {
    user_ = user;
    lock_screen_->hide();
    screens_->setEnabled(true);
    idle_.start();
    retranslate();
    emit user_changed();
}

void ConsoleSession::set_lock_after_minutes(int minutes) {
    set_lock_after_ms(std::max(0, minutes) * 60'000);
}

void ConsoleSession::set_lock_after_ms(int milliseconds) {
    idle_.set_timeout_ms(milliseconds);
}

void ConsoleSession::lock() {
    if (!user_) {
        return;  // nobody to lock out: without accounts the console never locks
    }
    if (runs_.device_active()) {
        // The lock would hide the run, its Stop and its Pain button from whoever watches the patient: not
        // while the device can move. The idle time counts again from when it stops.
        idle_.start();
        return;
    }
    idle_.stop();
    screens_->setEnabled(false);
    lock_screen_->lock(QString::fromStdString(user_->name), clinic_.store());
    retranslate();
}

bool ConsoleSession::locked() const {
    return !lock_screen_->isHidden();
}

void ConsoleSession::retranslate() {
    if (user_) {
        const QString role = user_->role == sessions::UserRole::kAdmin ? tr("admin") : tr("therapist");
        status_->setText(locked() ? tr("Locked: %1 (%2)").arg(QString::fromStdString(user_->name), role)
                                  : tr("Logged in: %1 (%2)").arg(QString::fromStdString(user_->name), role));
    } else if (accounts_required()) {
        status_->setText(tr("Nobody is logged in"));
    } else {
        status_->setText(tr("No user accounts: anyone here sees and changes every patient"));
    }
    // The status bar gives its stretch to the profile's line: this one keeps room for all of its words.
    status_->setMinimumWidth(status_->sizeHint().width());
}

}  // namespace talus::ui
