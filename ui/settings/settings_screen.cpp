#include "settings/settings_screen.hpp"

#include <array>

#include <QComboBox>
#include <QDir>
#include <QEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>

#include "common/dialog_guard.hpp"
#include "common/key_bindings.hpp"
#include "common/translations.hpp"
#include "settings/profile_source.hpp"
#include "talus/kinematics/device_profile_json.hpp"
#include "talus/sessions/store_error.hpp"
#include "talus/sessions/store_location.hpp"

namespace talus::ui {

namespace {
const QString kFileChoice = QStringLiteral("file");
}

SettingsScreen::SettingsScreen(const ConsoleSettings& current, QWidget* parent)
    : QWidget(parent),
      current_(current),
      database_(new QLineEdit(current.database_path, this)),
      profile_(new QComboBox(this)),
      profile_file_(new QLineEdit(this)),
      language_(new QComboBox(this)),
      lock_after_(new QSpinBox(this)),
      apply_(new QPushButton(this)),
      browse_database_(new QPushButton(this)),
      browse_profile_(new QPushButton(this)),
      form_(new QFormLayout),
      sections_(new QVBoxLayout),
      message_(new QLabel(this)),
      message_words_(message_) {
    auto* layout = new QVBoxLayout(this);
    auto* form = form_;

    auto* database_row = new QHBoxLayout;
    database_->setObjectName(QStringLiteral("database_path"));
    database_->setClearButtonEnabled(true);
    connect(browse_database_, &QPushButton::clicked, this, [this] {
        if (!dialog_may_open()) {
            show_message(no_dialog_now_text, true);
            return;
        }
        const QString path = QFileDialog::getSaveFileName(
            this, tr("Where the database is"), database_->text(), tr("SQLite databases (*.sqlite *.db)"),
            nullptr, QFileDialog::DontConfirmOverwrite);
        if (!path.isEmpty()) {
            database_->setText(path);
        }
    });
    database_row->addWidget(database_, 1);
    database_row->addWidget(browse_database_);
    bind_keys(*browse_database_, KeyAction::kChooseDatabase);
    form->addRow(new QLabel(this), database_row);

    profile_->setObjectName(QStringLiteral("device_profile"));
    // Worded in retranslate(), in this order.
    profile_->addItem(QString(), kBuiltinDefaultProfile);
    profile_->addItem(QString(), kBuiltinPaperProfile);
    profile_->addItem(QString(), kFileChoice);
    auto* profile_row = new QHBoxLayout;
    profile_file_->setObjectName(QStringLiteral("device_profile_file"));
    connect(browse_profile_, &QPushButton::clicked, this, [this] {
        if (!dialog_may_open()) {
            show_message(no_dialog_now_text, true);
            return;
        }
        const QString path = QFileDialog::getOpenFileName(this, tr("Device profile"), profile_file_->text(),
                                                          tr("Device profiles (*.json)"));
        if (!path.isEmpty()) {
            profile_file_->setText(path);
            profile_->setCurrentIndex(profile_->findData(kFileChoice));
        }
    });
    profile_row->addWidget(profile_);
    profile_row->addWidget(profile_file_, 1);
    profile_row->addWidget(browse_profile_);
    bind_keys(*browse_profile_, KeyAction::kChooseProfileFile);
    form->addRow(new QLabel(this), profile_row);
    if (is_builtin_profile(current.device_profile)) {
        profile_->setCurrentIndex(profile_->findData(current.device_profile));
    } else {
        profile_->setCurrentIndex(profile_->findData(kFileChoice));
        profile_file_->setText(current.device_profile);
    }
    auto show_file_field = [this] { profile_file_->setEnabled(profile_->currentData() == kFileChoice); };
    connect(profile_, &QComboBox::currentIndexChanged, this, show_file_field);
    show_file_field();

    language_->setObjectName(QStringLiteral("language"));
    for (const QString& language : available_languages()) {
        language_->addItem(language_name(language), language);
    }
    language_->setCurrentIndex(std::max(0, language_->findData(current.language)));
    form->addRow(new QLabel(this), language_);
    lock_after_->setObjectName(QStringLiteral("lock_after_minutes"));
    lock_after_->setRange(0, kMaxLockAfterMinutes);
    lock_after_->setValue(current.lock_after_minutes);
    form->addRow(new QLabel(this), lock_after_);
    layout->addLayout(form);

    auto* buttons = new QHBoxLayout;
    buttons->addStretch(1);
    apply_->setObjectName(QStringLiteral("apply_settings"));
    bind_keys(*apply_, KeyAction::kApplySettings);
    connect(apply_, &QPushButton::clicked, this, &SettingsScreen::apply);
    buttons->addWidget(apply_);
    layout->addLayout(buttons);
    message_->setObjectName(QStringLiteral("settings_message"));
    message_->setWordWrap(true);
    message_->setTextFormat(Qt::PlainText);
    layout->addWidget(message_);
    layout->addLayout(sections_);
    layout->addStretch(1);
    retranslate();
}

void SettingsScreen::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) {
        retranslate();
    }
    QWidget::changeEvent(event);
}

void SettingsScreen::retranslate() {
    // The form's rows, top to bottom: database, device profile, language, idle lock. Each label's mnemonic
    // takes the focus to its field.
    const std::array<QString, 4> row_labels{tr("&Database"), tr("Device &profile"), tr("&Language"),
                                            tr("Loc&k after idle")};
    const std::array<QWidget*, 4> row_fields{database_, profile_, language_, lock_after_};
    for (int row = 0; row < form_->rowCount() && row < static_cast<int>(row_labels.size()); ++row) {
        if (auto* label = qobject_cast<QLabel*>(form_->itemAt(row, QFormLayout::LabelRole)->widget())) {
            label->setText(row_labels[static_cast<std::size_t>(row)]);
            label->setBuddy(row_fields[static_cast<std::size_t>(row)]);
        }
    }
    browse_database_->setText(tr("&Choose…"));
    database_->setToolTip(tr(
        "An SQLite file on this computer, or a clinic's PostgreSQL server: postgresql://user@host/clinic"));
    browse_profile_->setText(tr("Ch&oose…"));
    profile_->setItemText(profile_->findData(kBuiltinDefaultProfile), tr("Built-in: default device"));
    profile_->setItemText(profile_->findData(kBuiltinPaperProfile), tr("Built-in: the paper's geometry"));
    profile_->setItemText(profile_->findData(kFileChoice), tr("From a file"));
    profile_file_->setPlaceholderText(tr("Device profile file (.json)"));
    apply_->setText(tr("&Apply"));
    lock_after_->setSuffix(tr(" min"));
    lock_after_->setSpecialValueText(tr("never"));
    lock_after_->setToolTip(
        tr("With user accounts, the console locks after this long without use (0: never)."));
    message_words_.reword();
}

QString SettingsScreen::chosen_profile_source() const {
    const QString choice = profile_->currentData().toString();
    return choice == kFileChoice ? profile_file_->text().trimmed() : choice;
}

ConsoleSettings SettingsScreen::edited() const {
    return {database_->text().trimmed(), chosen_profile_source(), language_->currentData().toString(),
            lock_after_->value()};
}

QString SettingsScreen::check_database_path(const QString& path) const {
    if (path.isEmpty()) {
        return tr("Choose where the database is.");
    }
    if (path.contains(QStringLiteral("://"))) {
        return check_database_uri(path);
    }
    const QFileInfo file(path);
    if (file.exists() && !file.isFile()) {
        return tr("The database path %1 is a folder, not a file.").arg(path);
    }
    const QFileInfo folder(file.absolutePath());
    if (folder.exists() && !folder.isDir()) {
        return tr("The database folder %1 is a file.").arg(folder.filePath());
    }
    if (folder.exists() && !folder.isWritable()) {
        return tr("The database folder %1 cannot be written to.").arg(folder.filePath());
    }
    return {};
}

QString SettingsScreen::check_database_uri(const QString& uri) const {
    // Whether the server answers is for Apply to find out (the clinic connects); this is the address itself.
    const std::string text = uri.toStdString();
    const QString shown = QString::fromStdString(sessions::uri_without_password(text));
    try {
        sessions::StoreLocation::parse(text);
    } catch (const sessions::StoreError& error) {
        return tr("The database address %1 cannot be used: %2")
            .arg(shown, QString::fromStdString(error.what()));
    }
    // The field is saved with the console's settings, in a file anyone with the account can read.
    if (shown.toStdString() != text) {
        return tr("The database address %1 holds a password, which would be saved in the console's settings: "
                  "keep it in ~/.pgpass (or PGPASSWORD) instead.")
            .arg(shown);
    }
    return {};
}

void SettingsScreen::add_section(QWidget* section) {
    section->setParent(this);
    sections_->addWidget(section);
}

void SettingsScreen::show_message(const QString& message, bool problem) {
    show_message(fixed_wording(message), problem);
}

void SettingsScreen::show_message(Wording message, bool problem) {
    message_->setStyleSheet(problem ? QStringLiteral("QLabel { color: #b3261e; }") : QString());
    message_words_.show(std::move(message));
}

void SettingsScreen::refuse(const QString& why, const ConsoleSettings& in_use) {
    current_ = in_use;
    show_message([why] { return tr("Not applied: %1").arg(why); }, true);
}

bool SettingsScreen::apply() {
    const ConsoleSettings settings = edited();
    if (const QString problem = check_database_path(settings.database_path); !problem.isEmpty()) {
        // The check is made again for the words, so that they follow the language.
        show_message(
            [this, path = settings.database_path, problem] {
                const QString again = check_database_path(path);
                return tr("Not applied: %1").arg(again.isEmpty() ? problem : again);
            },
            true);
        return false;
    }
    kinematics::DeviceProfile profile;
    try {
        profile = load_profile(settings.device_profile);
    } catch (const std::exception& error) {
        show_message(
            [why = QString::fromStdString(error.what())] {
                return tr("Not applied: the device profile cannot be used: %1").arg(why);
            },
            true);
        return false;
    }
    const bool language_changed = settings.language != current_.language;
    current_ = settings;
    // Worded after the switch too: the notice is read in the language just chosen.
    show_message(
        [name = QString::fromStdString(profile.name), language_changed] {
            QString notice = tr("Applied. Device profile “%1”.").arg(name);
            if (language_changed) {
                notice += QLatin1Char(' ') + tr("The language was changed.");
            }
            return notice;
        },
        false);
    emit applied(settings, profile);
    return true;
}

}  // namespace talus::ui
