#include "console_options.hpp"

#include <cstdio>
#include <cstdlib>

#include <QCommandLineParser>
#include <QSettings>

#include "common/translations.hpp"
#include "settings/profile_source.hpp"

namespace talus::console {

namespace {

[[noreturn]] void refuse(const QString& message) {
    std::fprintf(stderr, "talus: %s\n", qPrintable(message));
    std::exit(2);
}

}  // namespace

ConsoleStart prepare_console_start(QCoreApplication& app, const QString& description,
                                   const QStringList& extra_positional) {
    QCommandLineParser parser;
    parser.setApplicationDescription(description);
    parser.addHelpOption();
    parser.addVersionOption();
    const QCommandLineOption language({QStringLiteral("l"), QStringLiteral("language")},
                                      QStringLiteral("Language for this start: en or es."),
                                      QStringLiteral("language"));
    const QCommandLineOption profile(
        {QStringLiteral("p"), QStringLiteral("profile")},
        QStringLiteral("Device profile for this start: builtin:default, builtin:paper or a .json file."),
        QStringLiteral("profile"));
    const QCommandLineOption database({QStringLiteral("d"), QStringLiteral("database")},
                                      QStringLiteral("SQLite database file for this start."),
                                      QStringLiteral("file"));
    parser.addOptions({language, profile, database});
    for (const QString& name : extra_positional) {
        parser.addPositionalArgument(name, name);
    }
    parser.process(app);  // --help and --version exit here
    if (parser.positionalArguments().size() != extra_positional.size()) {
        refuse(QStringLiteral("expected %1 argument(s) (%2), got %3; see --help")
                   .arg(extra_positional.size())
                   .arg(extra_positional.join(QStringLiteral(", ")))
                   .arg(parser.positionalArguments().size()));
    }

    ConsoleStart start;
    const QSettings store;
    start.settings = ui::load_console_settings(store);
    if (parser.isSet(language)) {
        start.settings.language = parser.value(language);
        if (!ui::available_languages().contains(start.settings.language)) {
            refuse(QStringLiteral("--language %1: the console speaks %2")
                       .arg(start.settings.language, ui::available_languages().join(QStringLiteral(", "))));
        }
    }
    if (parser.isSet(database)) {
        start.settings.database_path = parser.value(database);
    }
    if (parser.isSet(profile)) {
        start.settings.device_profile = parser.value(profile);
        try {
            start.profile = ui::load_profile(start.settings.device_profile);
        } catch (const std::exception& error) {
            refuse(QStringLiteral("--profile %1: %2").arg(start.settings.device_profile, error.what()));
        }
    } else {
        const ui::SavedProfile saved = ui::load_saved_profile(start.settings.device_profile);
        start.settings.device_profile = saved.source;
        start.profile = saved.profile;
        start.problem = saved.problem;
        start.run_block = saved.run_block;
    }
    // The main window installs the language (and replaces it when Settings change it); a saved language
    // that is no longer shipped is said here, and the window starts in English.
    if (!ui::available_languages().contains(start.settings.language)) {
        start.problem = [saved = start.problem, language = start.settings.language] {
            return ((saved ? saved() : QString()) +
                    QStringLiteral(" The language %1 is not available.").arg(language))
                .trimmed();
        };
    }
    return start;
}

}  // namespace talus::console
