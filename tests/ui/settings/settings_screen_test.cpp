// Settings refuse what cannot be used, say why, and change nothing; what can be used is applied.
#include "settings/settings_screen.hpp"

#include <QComboBox>
#include <QLabel>
#include <QLineEdit>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

#include "settings/profile_source.hpp"
#include "support/console_settings_in.hpp"
#include "support/ui_test_support.hpp"

using talus::ui::ConsoleSettings;
using talus::ui::SettingsScreen;

using talus::ui::test::settings_in;

namespace {
QString write_file(const QTemporaryDir& dir, const QString& name, const QByteArray& text) {
    QFile file(dir.filePath(name));
    file.open(QIODevice::WriteOnly);
    file.write(text);
    return file.fileName();
}
}  // namespace

class SettingsScreenTest : public QObject {
    Q_OBJECT
  private slots:
    void a_profile_file_that_does_not_parse_is_refused_with_the_reason() {
        QTemporaryDir dir;
        SettingsScreen screen(settings_in(dir));
        QSignalSpy applied(&screen, &SettingsScreen::applied);
        const QString broken = write_file(dir, QStringLiteral("broken.json"), "{\"name\": \"x\", ");
        screen.profile_box()->setCurrentIndex(screen.profile_box()->findData(QStringLiteral("file")));
        screen.profile_file_edit()->setText(broken);
        QVERIFY(!screen.apply());
        QCOMPARE(applied.count(), 0);
        QVERIFY2(screen.message()->text().contains(QStringLiteral("broken.json")),
                 qPrintable(screen.message()->text()));
    }

    void a_profile_missing_a_field_names_the_field() {
        QTemporaryDir dir;
        SettingsScreen screen(settings_in(dir));
        const QString incomplete = write_file(dir, QStringLiteral("incomplete.json"),
                                              R"({"name": "x", "base_radius_m": 0.1, "platform_radius_m": 0.1,
                                                  "stroke_min_m": 0.165, "pivot_height_m": 0.215})");
        screen.profile_box()->setCurrentIndex(screen.profile_box()->findData(QStringLiteral("file")));
        screen.profile_file_edit()->setText(incomplete);
        QVERIFY(!screen.apply());
        QVERIFY2(screen.message()->text().contains(QStringLiteral("stroke_max_m")),
                 qPrintable(screen.message()->text()));
    }

    void a_database_path_that_is_a_folder_is_refused() {
        QTemporaryDir dir;
        SettingsScreen screen(settings_in(dir));
        screen.database_edit()->setText(dir.path());
        QVERIFY(!screen.apply());
        QVERIFY(screen.message()->text().contains(QStringLiteral("folder")));
    }

    void a_server_address_is_checked_and_one_with_a_password_is_refused_without_showing_it() {
        QTemporaryDir dir;
        SettingsScreen screen(settings_in(dir));
        screen.database_edit()->setText(QStringLiteral("mysql://db/clinic"));
        QVERIFY(!screen.apply());
        QVERIFY2(screen.message()->text().contains(QStringLiteral("mysql://")),
                 qPrintable(screen.message()->text()));
        screen.database_edit()->setText(QStringLiteral("postgresql://ana:s3cret@db/clinic"));
        QVERIFY(!screen.apply());
        QVERIFY2(screen.message()->text().contains(QStringLiteral("~/.pgpass")),
                 qPrintable(screen.message()->text()));
        QVERIFY(!screen.message()->text().contains(QStringLiteral("s3cret")));
        QVERIFY(screen.message()->text().contains(QStringLiteral("postgresql://ana@db/clinic")));
    }

    void a_good_choice_is_applied_with_its_profile() {
        QTemporaryDir dir;
        SettingsScreen screen(settings_in(dir));
        QSignalSpy applied(&screen, &SettingsScreen::applied);
        screen.profile_box()->setCurrentIndex(
            screen.profile_box()->findData(talus::ui::kBuiltinPaperProfile));
        screen.language_box()->setCurrentIndex(screen.language_box()->findData(QStringLiteral("es")));
        QVERIFY(screen.apply());
        QCOMPARE(applied.count(), 1);
        const auto settings = applied.at(0).at(0).value<ConsoleSettings>();
        QCOMPARE(settings.device_profile, talus::ui::kBuiltinPaperProfile);
        QCOMPARE(settings.language, QStringLiteral("es"));
        QVERIFY2(screen.message()->text().contains(QStringLiteral("The language was changed.")),
                 qPrintable(screen.message()->text()));
        QVERIFY(!screen.message()->text().contains(QStringLiteral("started again")));
    }
};

TALUS_UI_SUITE(settings, SettingsScreenTest);
#include "settings_screen_test.moc"
