#include "talus/ui/settings_screen.hpp"

#include <QComboBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QVBoxLayout>

#include "talus/kinematics/device_profile_json.hpp"
#include "talus/ui/profile_source.hpp"
#include "talus/ui/translations.hpp"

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
      apply_(new QPushButton(tr("Apply"), this)),
      message_(new QLabel(this)) {
    auto* layout = new QVBoxLayout(this);
    auto* form = new QFormLayout;

    auto* database_row = new QHBoxLayout;
    database_->setObjectName(QStringLiteral("database_path"));
    auto* browse_database = new QPushButton(tr("Choose…"), this);
    connect(browse_database, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getSaveFileName(
            this, tr("Where the database is"), database_->text(), tr("SQLite databases (*.sqlite *.db)"),
            nullptr, QFileDialog::DontConfirmOverwrite);
        if (!path.isEmpty()) {
            database_->setText(path);
        }
    });
    database_row->addWidget(database_, 1);
    database_row->addWidget(browse_database);
    form->addRow(tr("Database"), database_row);

    profile_->setObjectName(QStringLiteral("device_profile"));
    profile_->addItem(tr("Built-in: default device"), kBuiltinDefaultProfile);
    profile_->addItem(tr("Built-in: the paper's geometry"), kBuiltinPaperProfile);
    profile_->addItem(tr("From a file"), kFileChoice);
    auto* profile_row = new QHBoxLayout;
    profile_file_->setObjectName(QStringLiteral("device_profile_file"));
    profile_file_->setPlaceholderText(tr("Device profile file (.json)"));
    auto* browse_profile = new QPushButton(tr("Choose…"), this);
    connect(browse_profile, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, tr("Device profile"), profile_file_->text(),
                                                          tr("Device profiles (*.json)"));
        if (!path.isEmpty()) {
            profile_file_->setText(path);
            profile_->setCurrentIndex(profile_->findData(kFileChoice));
        }
    });
    profile_row->addWidget(profile_);
    profile_row->addWidget(profile_file_, 1);
    profile_row->addWidget(browse_profile);
    form->addRow(tr("Device profile"), profile_row);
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
    form->addRow(tr("Language"), language_);
    layout->addLayout(form);

    auto* buttons = new QHBoxLayout;
    buttons->addStretch(1);
    apply_->setObjectName(QStringLiteral("apply_settings"));
    connect(apply_, &QPushButton::clicked, this, &SettingsScreen::apply);
    buttons->addWidget(apply_);
    layout->addLayout(buttons);
    message_->setObjectName(QStringLiteral("settings_message"));
    message_->setWordWrap(true);
    message_->setTextFormat(Qt::PlainText);
    layout->addWidget(message_);
    layout->addStretch(1);
}

QString SettingsScreen::chosen_profile_source() const {
    const QString choice = profile_->currentData().toString();
    return choice == kFileChoice ? profile_file_->text().trimmed() : choice;
}

ConsoleSettings SettingsScreen::edited() const {
    return {database_->text().trimmed(), chosen_profile_source(), language_->currentData().toString()};
}

QString SettingsScreen::check_database_path(const QString& path) const {
    if (path.isEmpty()) {
        return tr("Choose where the database is.");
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

void SettingsScreen::show_message(const QString& message, bool problem) {
    message_->setStyleSheet(problem ? QStringLiteral("QLabel { color: #b3261e; }") : QString());
    message_->setText(message);
}

bool SettingsScreen::apply() {
    const ConsoleSettings settings = edited();
    if (const QString problem = check_database_path(settings.database_path); !problem.isEmpty()) {
        show_message(tr("Not applied: %1").arg(problem), true);
        return false;
    }
    kinematics::DeviceProfile profile;
    try {
        profile = load_profile(settings.device_profile);
    } catch (const std::exception& error) {
        show_message(tr("Not applied: the device profile cannot be used: %1")
                         .arg(QString::fromStdString(error.what())),
                     true);
        return false;
    }
    QString notice = tr("Applied. Device profile “%1”.").arg(QString::fromStdString(profile.name));
    if (settings.language != current_.language) {
        notice += QLatin1Char(' ') + tr("The language changes when the console is started again.");
    }
    current_ = settings;
    show_message(notice, false);
    emit applied(settings, profile);
    return true;
}

}  // namespace talus::ui
