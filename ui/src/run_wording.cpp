#include "talus/ui/run_wording.hpp"

#include <QCoreApplication>
#include <QDateTime>

namespace talus::ui {

namespace {
// lupdate files free-function tr() calls under the enclosing namespace, so that is the context the .ts
// files hold these messages in; looking them up anywhere else leaves them in English.
QString tr(const char* text) {
    return QCoreApplication::translate("talus::ui", text);
}
}  // namespace

QString outcome_label(const std::optional<sessions::RunOutcome>& outcome) {
    if (!outcome) {
        return tr("interrupted");
    }
    switch (*outcome) {
        case sessions::RunOutcome::kCompleted:
            return tr("completed");
        case sessions::RunOutcome::kStopped:
            return tr("stopped");
        case sessions::RunOutcome::kEmergencyStop:
            return tr("emergency stop");
        case sessions::RunOutcome::kDeviceFault:
            return tr("device fault");
    }
    return {};
}

QString event_label(sessions::EventKind kind) {
    switch (kind) {
        case sessions::EventKind::kPause:
            return tr("paused");
        case sessions::EventKind::kResume:
            return tr("resumed");
        case sessions::EventKind::kStop:
            return tr("stopped");
        case sessions::EventKind::kEmergencyStop:
            return tr("emergency stop");
        case sessions::EventKind::kFault:
            return tr("fault");
        case sessions::EventKind::kNote:
            return tr("note");
    }
    return {};
}

QString iso_to_local_text(const std::string& iso8601) {
    const QDateTime time = QDateTime::fromString(QString::fromStdString(iso8601), Qt::ISODate);
    return time.isValid() ? time.toLocalTime().toString(QStringLiteral("yyyy-MM-dd HH:mm"))
                          : QString::fromStdString(iso8601);
}

}  // namespace talus::ui
