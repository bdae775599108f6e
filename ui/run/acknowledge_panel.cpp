#include "run/acknowledge_panel.hpp"

#include <QEvent>
#include <QHBoxLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QPushButton>
#include <QTextDocument>
#include <QVBoxLayout>

#include "common/exercise_wording.hpp"
#include "common/key_bindings.hpp"

namespace talus::ui {

AcknowledgePanel::AcknowledgePanel(QWidget* parent) : QFrame(parent) {
    setObjectName(QStringLiteral("acknowledgePanel"));
    setStyleSheet(QStringLiteral(
        "#acknowledgePanel { background: #fff4ce; border: 3px solid #c62828; border-radius: 6px; }"
        "#acknowledgePanel QLabel { color: #1a1a1a; }"));
    title_ = new QLabel(this);
    title_->setStyleSheet(QStringLiteral("font-size: 14pt; font-weight: bold;"));
    title_->setWordWrap(true);
    happened_ = new QLabel(this);
    happened_->setWordWrap(true);
    happened_->setTextFormat(Qt::PlainText);
    checks_ = new QLabel(this);
    checks_->setWordWrap(true);
    checks_->setTextFormat(Qt::RichText);
    acknowledge_ = new QPushButton(this);
    acknowledge_->setObjectName(QStringLiteral("acknowledge"));
    acknowledge_->setMinimumHeight(44);
    bind_keys(*acknowledge_, KeyAction::kAcknowledge);
    acknowledge_->setAutoDefault(true);  // Enter presses it when it has the focus
    acknowledge_->installEventFilter(this);

    auto* words = new QVBoxLayout();
    words->addWidget(title_);
    words->addWidget(happened_);
    words->addWidget(checks_);
    auto* layout = new QHBoxLayout(this);
    layout->addLayout(words, 1);
    layout->addWidget(acknowledge_, 0, Qt::AlignBottom);
    connect(acknowledge_, &QPushButton::clicked, this, &AcknowledgePanel::acknowledged);
    hide();
    retranslate();
}

void AcknowledgePanel::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) {
        retranslate();
    }
    QFrame::changeEvent(event);
}

bool AcknowledgePanel::eventFilter(QObject* watched, QEvent* event) {
    if (watched == acknowledge_ &&
        (event->type() == QEvent::KeyPress || event->type() == QEvent::KeyRelease)) {
        if (static_cast<QKeyEvent*>(event)->key() == Qt::Key_Space) {
            return true;  // never acknowledged by the emergency-stop key
        }
    }
    return QFrame::eventFilter(watched, event);
}

void AcknowledgePanel::show_latch(const clinic::StopLatch& latch) {
    latch_ = latch;
    retranslate();
    show();
}

void AcknowledgePanel::retranslate() {
    title_->setText(tr("Check the patient, then acknowledge"));
    acknowledge_->setText(tr("&Acknowledge:\nthe patient is checked"));
    acknowledge_->setToolTip(tr("Alt+A, or Tab to it and Enter. Home and Start stay off until then."));
    happened_->setText(what_happened());
    checks_->setText(what_to_check());
}

QString AcknowledgePanel::what_happened() const {
    if (latch_.halt_unconfirmed) {
        return tr(
            "THE DEVICE DID NOT CONFIRM THAT IT STOPPED. Press the platform's hardware emergency stop "
            "now, or switch the platform off.");
    }
    const bool fault = latch_.cause == clinic::StopLatch::Cause::kDeviceFault;
    const QString reason = QString::fromStdString(latch_.reason);
    if (latch_.during_homing) {
        return fault ? tr("A device fault halted the platform while it was homing: %1.").arg(reason)
                     : tr("The emergency stop halted the platform while it was homing.");
    }
    const QString at = clock_text(latch_.plan_time_s);
    return fault ? tr("A device fault halted the platform at %1 of the plan: %2.").arg(at, reason)
                 : tr("The emergency stop halted the platform at %1 of the plan.").arg(at);
}

QString AcknowledgePanel::what_to_check() const {
    QStringList checks;
    if (latch_.halt_unconfirmed) {
        checks << tr(
            "First press the platform's hardware emergency stop, or switch the platform off: the console "
            "sent its stop, but the device did not say that it stopped, and it may still move.");
    }
    checks << QStringList{
        tr("Ask the patient about pain and look at the ankle and the foot: the platform stopped where it "
           "was, "
           "and may hold the ankle there."),
        tr("If the ankle is held in an uncomfortable position, loosen the straps and lift the foot off the "
           "plate before anything moves again."),
        tr("Check that nothing touches or blocks the platform and its three actuators."),
    };
    if (latch_.cause == clinic::StopLatch::Cause::kDeviceFault) {
        checks << tr(
            "The device reported a fault: it will be homed again before the next run. If the same "
            "fault comes back, do not use the platform and call its technician.");
    }
    checks << tr("Then press Acknowledge. Home and Start stay off until you do.");
    QString items;
    for (const QString& check : checks) {
        items += QStringLiteral("<li>%1</li>").arg(check.toHtmlEscaped());
    }
    return QStringLiteral("<ul style=\"margin: 0\">%1</ul>").arg(items);
}

QString AcknowledgePanel::text() const {
    QTextDocument checks;
    checks.setHtml(checks_->text());
    return title_->text() + QLatin1Char('\n') + happened_->text() + QLatin1Char('\n') + checks.toPlainText();
}

}  // namespace talus::ui
