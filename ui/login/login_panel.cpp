#include "login/login_panel.hpp"

#include <QEvent>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QVBoxLayout>

#include "talus/clinic/accounts.hpp"

namespace talus::ui {

LoginPanel::LoginPanel(QWidget* parent)
    : QWidget(parent),
      name_label_(new QLabel(this)),
      name_(new QLineEdit(this)),
      password_label_(new QLabel(this)),
      password_(new QLineEdit(this)),
      log_in_(new QPushButton(this)),
      message_(new QLabel(this)) {
    auto* layout = new QVBoxLayout(this);
    auto* form = new QFormLayout;
    name_->setObjectName(QStringLiteral("login_name"));
    password_->setObjectName(QStringLiteral("login_password"));
    password_->setEchoMode(QLineEdit::Password);
    form->addRow(name_label_, name_);
    form->addRow(password_label_, password_);
    layout->addLayout(form);
    log_in_->setObjectName(QStringLiteral("log_in"));
    log_in_->setDefault(true);
    layout->addWidget(log_in_);
    message_->setObjectName(QStringLiteral("login_message"));
    message_->setWordWrap(true);
    message_->setTextFormat(Qt::PlainText);
    message_->setStyleSheet(QStringLiteral("color: #b00020;"));
    layout->addWidget(message_);
    connect(log_in_, &QPushButton::clicked, this, &LoginPanel::submit);
    // Enter in either field submits, as in any login form.
    connect(name_, &QLineEdit::returnPressed, this, &LoginPanel::submit);
    connect(password_, &QLineEdit::returnPressed, this, &LoginPanel::submit);
    retranslate();
}

void LoginPanel::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) {
        retranslate();
    }
    QWidget::changeEvent(event);
}

void LoginPanel::retranslate() {
    name_label_->setText(tr("User name"));
    password_label_->setText(tr("Password"));
    log_in_->setText(tr("Log in"));
}

void LoginPanel::fix_name(const QString& name) {
    name_->setText(name);
    name_->setReadOnly(!name.isEmpty());
}

void LoginPanel::reset() {
    password_->clear();
    message_->clear();
    (name_->text().isEmpty() ? name_ : password_)->setFocus();
}

void LoginPanel::show_problem(const QString& text) {
    message_->setText(text);
}

void LoginPanel::submit() {
    if (store_ == nullptr) {
        message_->setText(tr("No database is open: nobody can log in."));
        return;
    }
    const std::string name = name_->text().trimmed().toStdString();
    if (name.empty()) {
        message_->setText(tr("Type your user name."));
        name_->setFocus();
        return;
    }
    try {
        const sessions::UserAccount user =
            clinic::Accounts(*store_).log_in(name, password_->text().toStdString());
        password_->clear();
        message_->clear();
        emit logged_in(user);
    } catch (const std::exception& error) {
        password_->clear();
        password_->setFocus();
        message_->setText(tr("Not logged in: %1").arg(QString::fromStdString(error.what())));
    }
}

}  // namespace talus::ui
