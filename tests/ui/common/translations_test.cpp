// Spanish is compiled in and complete.
#include "common/translations.hpp"

#include <QFile>
#include <QRegularExpression>
#include <QTranslator>
#include <QXmlStreamReader>
#include <QtTest>

#include "common/clinical_labels.hpp"
#include "common/run_wording.hpp"
#include "support/ui_test_support.hpp"

namespace {

struct Translated {
    QString source;
    QString translation;
    bool numerus_form = false;  // one of a plural's forms, which differ from the source in English too
};

/// Every message of a .ts file with a translation (each numerus form apart).
std::vector<Translated> translated_messages(const QString& path) {
    QFile file(path);
    std::vector<Translated> messages;
    if (!file.open(QIODevice::ReadOnly)) {
        return messages;
    }
    QXmlStreamReader xml(&file);
    QString source;
    bool numerus = false;
    while (!xml.atEnd()) {
        if (!xml.readNextStartElement()) {
            continue;
        }
        if (xml.name() == QLatin1String("message")) {
            numerus = xml.attributes().value(QStringLiteral("numerus")) == QLatin1String("yes");
        } else if (xml.name() == QLatin1String("source")) {
            source = xml.readElementText();
        } else if (xml.name() == QLatin1String("translation") && !numerus) {
            const QString text = xml.readElementText();
            if (!text.isEmpty()) {
                messages.push_back({source, text, false});
            }
        } else if (xml.name() == QLatin1String("numerusform")) {
            const QString text = xml.readElementText();
            if (!text.isEmpty()) {
                messages.push_back({source, text, true});
            }
        }
    }
    return messages;
}

/// The format placeholders a text holds (%1, %2, %n), each once, sorted.
QStringList placeholders(const QString& text) {
    QStringList found;
    auto matches = QRegularExpression(QStringLiteral("%(\\d+|n)")).globalMatch(text);
    while (matches.hasNext()) {
        found << matches.next().captured(0);
    }
    found.removeDuplicates();
    found.sort();
    return found;
}

}  // namespace

class TranslationsTest : public QObject {
    Q_OBJECT
  private slots:
    void spanish_is_compiled_into_the_program() {
        QTranslator spanish;
        QVERIFY(spanish.load(QStringLiteral(":/i18n/talus_es.qm")));
        QCoreApplication::installTranslator(&spanish);
        const QString dorsiflexion = talus::ui::movement_name(talus::kinematics::kTheta);
        QCoreApplication::removeTranslator(&spanish);
        QCOMPARE(dorsiflexion, QStringLiteral("Dorsiflexión / flexión plantar"));
        QCOMPARE(talus::ui::movement_name(talus::kinematics::kTheta),
                 QStringLiteral("Dorsiflexion / plantarflexion"));
    }

    void run_outcomes_are_spanish_too() {
        QTranslator spanish;
        QVERIFY(spanish.load(QStringLiteral(":/i18n/talus_es.qm")));
        QCoreApplication::installTranslator(&spanish);
        const QString completed = talus::ui::outcome_label(talus::sessions::RunOutcome::kCompleted);
        QCoreApplication::removeTranslator(&spanish);
        QCOMPARE(completed, QStringLiteral("completada"));
        QCOMPARE(talus::ui::outcome_label(talus::sessions::RunOutcome::kCompleted),
                 QStringLiteral("completed"));
    }

    void every_spanish_message_is_translated() {
        QFile ts(QStringLiteral(TALUS_SPANISH_TS));
        QVERIFY(ts.open(QIODevice::ReadOnly));
        const QString text = QString::fromUtf8(ts.readAll());
        QVERIFY(text.count(QStringLiteral("<message>")) > 50);
        QCOMPARE(text.count(QStringLiteral("type=\"unfinished\"")), 0);
    }

    // Issue 25.13: lupdate guessed "%1× {1°?}" for "%1°" and "%1× {1/10?}" for "%1/10" from other messages,
    // lrelease compiles unfinished guesses in, and the English session summary and PDF printed them.
    void no_translation_garbles_a_format_string() {
        for (const char* path : {TALUS_ENGLISH_TS, TALUS_SPANISH_TS}) {
            const bool english = QString::fromUtf8(path).endsWith(QStringLiteral("_en.ts"));
            for (const auto& [source, translation, numerus_form] :
                 translated_messages(QString::fromUtf8(path))) {
                const QString where = QStringLiteral("%1: \"%2\" -> \"%3\"").arg(path, source, translation);
                QVERIFY2(!english || numerus_form || translation == source,
                         qPrintable(where + QStringLiteral(": English is its source")));
                QVERIFY2(placeholders(translation) == placeholders(source), qPrintable(where));
                QVERIFY2(!translation.contains(QRegularExpression(QStringLiteral("\\{[^}]*\\?\\}"))),
                         qPrintable(where + QStringLiteral(": a guess of lupdate's")));
            }
        }
        QTranslator english;
        QVERIFY(english.load(QStringLiteral(":/i18n/talus_en.qm")));
        QCoreApplication::installTranslator(&english);
        const QString degrees = QCoreApplication::translate("talus::ui::RunSummaryModel", "%1°").arg(15.0);
        QCoreApplication::removeTranslator(&english);
        QCOMPARE(degrees, QStringLiteral("15°"));
    }

    void only_shipped_languages_install() {
        QVERIFY(!talus::ui::available_languages().contains(QStringLiteral("fr")));
        QCOMPARE(talus::ui::language_name(QStringLiteral("es")), QStringLiteral("Español"));
    }
};

TALUS_UI_SUITE(common, TranslationsTest);
#include "translations_test.moc"
