#include "settings/accounts_panel.hpp"

#include <QComboBox>
#include <QEvent>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QStackedWidget>
#include <QTableView>
#include <QVBoxLayout>

#include "login/console_session.hpp"
#include "login/first_admin_panel.hpp"
#include "settings/user_table_model.hpp"
#include "talus/clinic/accounts.hpp"
#include "talus/clinic/clinic.hpp"

namespace talus::ui {

namespace {

enum Page { kNoDatabase, kFirstAdmin, kManaged };

QLineEdit* password_field(const char* name, QWidget* parent) {
    auto* field = new QLineEdit(parent);
    field->setObjectName(QString::fromLatin1(name));
    field->setEchoMode(QLineEdit::Password);
    return field;
}

/// A password row of the form: its label (worded in retranslate) and the field.
QLineEdit* add_password_row(QFormLayout& form, QLabel*& label, const char* name, QWidget* page) {
    label = new QLabel(page);
    QLineEdit* field = password_field(name, page);
    form.addRow(label, field);
    return field;
}

/// A bold line across the form that says what the rows below it are for.
QLabel* add_title_row(QFormLayout& form, QWidget* page) {
    auto* title = new QLabel(page);
    title->setStyleSheet(QStringLiteral("font-weight: bold;"));
    form.addRow(title);
    return title;
}

QPushButton* add_button_row(QFormLayout& form, const char* name, QWidget* page) {
    auto* button = new QPushButton(page);
    button->setObjectName(QString::fromLatin1(name));
    form.addRow(QString(), button);
    return button;
}

}  // namespace

AccountsPanel::AccountsPanel(clinic::Clinic& clinic, ConsoleSession& session, QWidget* parent)
    : QGroupBox(parent),
      clinic_(clinic),
      session_(session),
      pages_(new QStackedWidget(this)),
      no_database_(new QLabel(this)),
      first_admin_(new FirstAdminPanel(this)),
      model_(new UserTableModel(this)),
      message_(new QLabel(this)),
      message_words_(message_) {
    setObjectName(QStringLiteral("accounts_panel"));
    auto* layout = new QVBoxLayout(this);
    no_database_->setWordWrap(true);
    // At the start the admin may be declined; here the panel is the offer itself, and declining is leaving
    // it.
    first_admin_->without_accounts_button()->hide();
    pages_->insertWidget(kNoDatabase, no_database_);
    pages_->insertWidget(kFirstAdmin, first_admin_);
    pages_->insertWidget(kManaged, build_managed_page());
    layout->addWidget(pages_);
    message_->setObjectName(QStringLiteral("accounts_message"));
    message_->setWordWrap(true);
    message_->setTextFormat(Qt::PlainText);
    layout->addWidget(message_);

    connect(first_admin_, &FirstAdminPanel::admin_created, this, [this](const sessions::UserAccount& admin) {
        session_.set_user(admin);
        show_message(
            [name = QString::fromStdString(admin.name)] {
                return tr("%1 is this database's admin and is logged in.").arg(name);
            },
            false);
    });
    connect(&clinic_, &clinic::Clinic::database_changed, this, [this] {
        message_words_.clear();
        refresh();
    });
    connect(&session_, &ConsoleSession::user_changed, this, &AccountsPanel::refresh);
    retranslate();
    refresh();
}

QWidget* AccountsPanel::build_managed_page() {
    auto* page = new QWidget(this);
    auto* row = new QHBoxLayout(page);
    row->setContentsMargins(0, 0, 0, 0);
    table_ = new QTableView(page);
    table_->setObjectName(QStringLiteral("user_table"));
    table_->setModel(model_);
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setSelectionMode(QAbstractItemView::SingleSelection);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->verticalHeader()->hide();
    table_->horizontalHeader()->setStretchLastSection(true);
    table_->setMinimumHeight(120);
    connect(table_->selectionModel(), &QItemSelectionModel::selectionChanged, this,
            &AccountsPanel::show_selection);
    row->addWidget(table_, 3);

    // One form for both, so that their fields line up: adding a user (an admin's rows), then a password.
    auto* forms = new QVBoxLayout;
    form_ = new QFormLayout;
    add_title_ = add_title_row(*form_, page);
    name_label_ = new QLabel(page);
    new_name_ = new QLineEdit(page);
    new_name_->setObjectName(QStringLiteral("new_user_name"));
    new_name_->setMaxLength(static_cast<int>(sessions::kUserNameMaxCharacters));
    form_->addRow(name_label_, new_name_);
    role_label_ = new QLabel(page);
    new_role_ = new QComboBox(page);
    new_role_->setObjectName(QStringLiteral("new_user_role"));
    new_role_->addItem(QString(), static_cast<int>(sessions::UserRole::kTherapist));
    new_role_->addItem(QString(), static_cast<int>(sessions::UserRole::kAdmin));
    form_->addRow(role_label_, new_role_);
    new_password_ = add_password_row(*form_, new_password_label_, "new_user_password", page);
    new_password_again_ = add_password_row(*form_, new_again_label_, "new_user_password_again", page);
    add_ = add_button_row(*form_, "add_user", page);
    add_rows_ = form_->rowCount();
    connect(add_, &QPushButton::clicked, this, &AccountsPanel::add_user);
    connect(new_password_again_, &QLineEdit::returnPressed, this, &AccountsPanel::add_user);

    password_title_ = add_title_row(*form_, page);
    password_title_->setObjectName(QStringLiteral("password_title"));
    password_ = add_password_row(*form_, password_label_, "user_password", page);
    password_again_ = add_password_row(*form_, again_label_, "user_password_again", page);
    set_password_ = add_button_row(*form_, "set_password", page);
    account_first_row_ = form_->rowCount();
    account_title_ = add_title_row(*form_, page);
    account_title_->setObjectName(QStringLiteral("account_title"));
    // Side by side: the form is as tall as the Settings screen may be.
    auto* account_buttons = new QHBoxLayout;
    access_ = new QPushButton(page);
    access_->setObjectName(QStringLiteral("account_access"));
    role_ = new QPushButton(page);
    role_->setObjectName(QStringLiteral("account_role"));
    account_buttons->addWidget(access_);
    account_buttons->addWidget(role_);
    form_->addRow(QString(), account_buttons);
    forms->addLayout(form_);
    connect(access_, &QPushButton::clicked, this, &AccountsPanel::toggle_access);
    connect(role_, &QPushButton::clicked, this, &AccountsPanel::toggle_role);
    connect(set_password_, &QPushButton::clicked, this, &AccountsPanel::set_password);
    connect(password_again_, &QLineEdit::returnPressed, this, &AccountsPanel::set_password);
    therapist_note_ = new QLabel(page);
    therapist_note_->setWordWrap(true);
    forms->addWidget(therapist_note_);
    forms->addStretch(1);
    row->addLayout(forms, 2);
    return page;
}

void AccountsPanel::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) {
        retranslate();
    }
    QGroupBox::changeEvent(event);
}

void AccountsPanel::retranslate() {
    setTitle(tr("User accounts"));
    no_database_->setText(tr("No database is open: its accounts are shown once one is."));
    add_title_->setText(tr("Add a user"));
    name_label_->setText(tr("&Name"));
    name_label_->setBuddy(new_name_);
    role_label_->setText(tr("&Role"));
    role_label_->setBuddy(new_role_);
    new_role_->setItemText(0, role_label(sessions::UserRole::kTherapist));
    new_role_->setItemText(1, role_label(sessions::UserRole::kAdmin));
    new_password_label_->setText(tr("Pass&word"));
    new_password_label_->setBuddy(new_password_);
    new_again_label_->setText(tr("Confir&m password"));
    new_again_label_->setBuddy(new_password_again_);
    add_->setText(tr("Add &user"));
    password_label_->setText(tr("New pa&ssword"));
    password_label_->setBuddy(password_);
    again_label_->setText(tr("R&epeat new password"));
    again_label_->setBuddy(password_again_);
    set_password_->setText(tr("Se&t password"));
    therapist_note_->setText(
        tr("Only an admin adds users, sets another user's password, or changes a user's role or account."));
    model_->retranslate();
    show_selection();
    message_words_.reword();
}

void AccountsPanel::refresh() {
    sessions::SessionStore* store = clinic_.store();
    if (store == nullptr) {
        pages_->setCurrentIndex(kNoDatabase);
        return;
    }
    first_admin_->set_store(store);
    if (!session_.accounts_required()) {
        pages_->setCurrentIndex(kFirstAdmin);
        return;
    }
    pages_->setCurrentIndex(kManaged);
    const QString selected = selected_name();
    try {
        model_->set_users(store->users());
    } catch (const std::exception& error) {
        model_->set_users({});
        show_message([why = QString::fromStdString(
                          error.what())] { return tr("The accounts cannot be read: %1").arg(why); },
                     true);
    }
    // The selection stays on whom it was on; at first it is the user logged in.
    const auto& user = session_.user();
    int row = -1;
    for (int candidate = 0; candidate < model_->rowCount() && !selected.isEmpty(); ++candidate) {
        if (model_->user_name(candidate) == selected) {
            row = candidate;
        }
    }
    if (row < 0 && user) {
        row = model_->row_of(user->id);
    }
    if (row >= 0) {
        table_->selectRow(row);
    }
    table_->resizeColumnsToContents();
    const bool admin = user && user->role == sessions::UserRole::kAdmin;
    for (int row = 0; row < add_rows_; ++row) {
        form_->setRowVisible(row, admin);
    }
    for (int row = account_first_row_; row < form_->rowCount(); ++row) {
        form_->setRowVisible(row, admin);
    }
    therapist_note_->setVisible(!admin);
    show_selection();
}

void AccountsPanel::show_users(sessions::SessionStore& store, std::int64_t user_id) {
    model_->set_users(store.users());
    table_->selectRow(model_->row_of(user_id));
    table_->resizeColumnsToContents();
}

int AccountsPanel::selected_row() const {
    const QModelIndexList rows = table_->selectionModel()->selectedRows();
    return rows.isEmpty() ? -1 : rows.front().row();
}

QString AccountsPanel::selected_name() const {
    const int row = selected_row();
    return row < 0 ? QString() : model_->user_name(row);
}

void AccountsPanel::show_selection() {
    const QString name = selected_name();
    const auto& user = session_.user();
    const bool admin = user && user->role == sessions::UserRole::kAdmin;
    const bool own = user && name == QString::fromStdString(user->name);
    const bool allowed = !name.isEmpty() && (admin || own);
    password_title_->setText(name.isEmpty() ? tr("Choose a user to set a password")
                                            : tr("Password of %1").arg(name));
    for (QWidget* field : {static_cast<QWidget*>(password_), static_cast<QWidget*>(password_again_),
                           static_cast<QWidget*>(set_password_)}) {
        field->setEnabled(allowed);
    }
    // The selected account, for an admin: another user's only.
    const int row = selected_row();
    account_title_->setText(row < 0 ? tr("Choose a user to change their account")
                            : own   ? tr("Your own account: another admin changes it")
                                    : tr("Account of %1").arg(name));
    const bool may_log_in = row < 0 || model_->may_log_in(row);
    const bool is_admin = row >= 0 && model_->user_role(row) == sessions::UserRole::kAdmin;
    access_->setText(may_log_in ? tr("Disa&ble account") : tr("Ena&ble account"));
    role_->setText(is_admin ? tr("Remove admin rig&hts") : tr("Give admin rig&hts"));
    access_->setEnabled(admin && row >= 0 && !own);
    role_->setEnabled(admin && row >= 0 && !own);
}

void AccountsPanel::show_message(Wording message, bool problem) {
    message_->setStyleSheet(problem ? QStringLiteral("QLabel { color: #b3261e; }") : QString());
    message_words_.show(std::move(message));
}

void AccountsPanel::add_user() {
    sessions::SessionStore* store = clinic_.store();
    if (store == nullptr || !add_->isVisible()) {
        return;
    }
    const QString name = new_name_->text().trimmed();
    if (new_password_->text() != new_password_again_->text()) {
        show_message([] { return tr("The two passwords differ; nobody was added."); }, true);
        new_password_again_->clear();
        new_password_again_->setFocus();
        return;
    }
    const auto role = static_cast<sessions::UserRole>(new_role_->currentData().toInt());
    try {
        clinic::Accounts accounts(*store);
        const sessions::UserAccount added =
            accounts.add_user(name.toStdString(), role, new_password_->text().toStdString(), session_.user());
        new_name_->clear();
        new_password_->clear();
        new_password_again_->clear();
        show_message([name = QString::fromStdString(added.name),
                      role] { return tr("%1 was added (%2).").arg(name, role_label(role)); },
                     false);
        show_users(*store, added.id);
    } catch (const std::exception& error) {
        show_message(
            [why = QString::fromStdString(error.what())] { return tr("Nobody was added: %1").arg(why); },
            true);
    }
}

int AccountsPanel::row_to_change(const QPushButton* button) const {
    const bool may_act = clinic_.store() != nullptr && session_.user() && button->isEnabled();
    return may_act ? selected_row() : -1;
}

void AccountsPanel::toggle_access() {
    sessions::SessionStore* store = clinic_.store();
    const int row = row_to_change(access_);
    if (row < 0) {
        return;
    }
    const QString name = model_->user_name(row);
    const bool may_log_in = !model_->may_log_in(row);
    try {
        const sessions::UserAccount changed =
            clinic::Accounts(*store).set_may_log_in(name.toStdString(), may_log_in, *session_.user());
        show_message(
            [name, may_log_in] {
                return may_log_in
                           ? tr("%1 may log in again.").arg(name)
                           : tr("%1 may no longer log in; what they recorded keeps their name.").arg(name);
            },
            false);
        show_users(*store, changed.id);
    } catch (const std::exception& error) {
        show_message([why = QString::fromStdString(
                          error.what())] { return tr("The account was not changed: %1").arg(why); },
                     true);
    }
}

void AccountsPanel::toggle_role() {
    sessions::SessionStore* store = clinic_.store();
    const int row = row_to_change(role_);
    if (row < 0) {
        return;
    }
    const QString name = model_->user_name(row);
    const sessions::UserRole role = model_->user_role(row) == sessions::UserRole::kAdmin
                                        ? sessions::UserRole::kTherapist
                                        : sessions::UserRole::kAdmin;
    try {
        const sessions::UserAccount changed =
            clinic::Accounts(*store).change_role(name.toStdString(), role, *session_.user());
        show_message([name, role] { return tr("%1 is now %2.").arg(name, role_label(role)); }, false);
        show_users(*store, changed.id);
    } catch (const std::exception& error) {
        show_message([why = QString::fromStdString(
                          error.what())] { return tr("The role was not changed: %1").arg(why); },
                     true);
    }
}

void AccountsPanel::set_password() {
    sessions::SessionStore* store = clinic_.store();
    const QString name = selected_name();
    if (store == nullptr || name.isEmpty() || !session_.user() || !set_password_->isEnabled()) {
        return;
    }
    if (password_->text() != password_again_->text()) {
        show_message([] { return tr("The two passwords differ; the password was not changed."); }, true);
        password_again_->clear();
        password_again_->setFocus();
        return;
    }
    try {
        clinic::Accounts(*store).change_password(name.toStdString(), password_->text().toStdString(),
                                                 *session_.user());
        password_->clear();
        password_again_->clear();
        show_message([name] { return tr("The password of %1 was changed.").arg(name); }, false);
    } catch (const std::exception& error) {
        show_message([why = QString::fromStdString(
                          error.what())] { return tr("The password was not changed: %1").arg(why); },
                     true);
    }
}

}  // namespace talus::ui
