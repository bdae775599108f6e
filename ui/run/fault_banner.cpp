#include "run/fault_banner.hpp"

#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>

namespace talus::ui {

FaultBanner::FaultBanner(QWidget* parent) : QFrame(parent) {
    setObjectName(QStringLiteral("faultBanner"));
    setFrameShape(QFrame::StyledPanel);
    message_ = new QLabel(this);
    message_->setWordWrap(true);
    message_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    // Always rich text, always escaped: a one-line notice with a quote in it was taken for plain text and
    // read &quot;.
    message_->setTextFormat(Qt::RichText);
    dismiss_ = new QPushButton(this);
    dismiss_->setFocusPolicy(Qt::NoFocus);
    auto* layout = new QHBoxLayout(this);
    layout->addWidget(message_, 1);
    layout->addWidget(dismiss_, 0, Qt::AlignTop);
    connect(dismiss_, &QPushButton::clicked, this, &QWidget::hide);
    hide();
    retranslate();
}

void FaultBanner::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) {
        retranslate();
    }
    QFrame::changeEvent(event);
}

void FaultBanner::retranslate() {
    dismiss_->setText(tr("Dismiss"));
    show_message();
}

void FaultBanner::set_colours(const QColor& background, const QColor& border) {
    setStyleSheet(QStringLiteral("#faultBanner { background: %1; border: 2px solid %2; border-radius: 4px; }"
                                 "#faultBanner QLabel { color: #1a1a1a; }")
                      .arg(background.name(), border.name()));
}

void FaultBanner::show_fault(Wording what_happened, Wording what_was_kept) {
    set_colours(QColor(0xfd, 0xe0, 0xdc), QColor(0xc6, 0x28, 0x28));
    fault_ = true;
    what_happened_ = std::move(what_happened);
    what_was_kept_ = std::move(what_was_kept);
    show_message();
    show();
}

void FaultBanner::show_notice(Wording message) {
    set_colours(QColor(0xff, 0xf4, 0xce), QColor(0xc9, 0x9a, 0x06));
    fault_ = false;
    what_happened_ = std::move(message);
    what_was_kept_ = {};
    show_message();
    show();
}

void FaultBanner::show_fault(const QString& what_happened, const QString& what_was_kept) {
    show_fault(fixed_wording(what_happened), fixed_wording(what_was_kept));
}

void FaultBanner::show_notice(const QString& message) {
    show_notice(fixed_wording(message));
}

void FaultBanner::show_message() {
    const QString happened = what_happened_ ? what_happened_() : QString();
    if (fault_) {
        const QString kept = what_was_kept_ ? what_was_kept_() : QString();
        message_->setText(
            QStringLiteral("<b>%1</b><br>%2").arg(happened.toHtmlEscaped(), kept.toHtmlEscaped()));
    } else {
        message_->setText(happened.toHtmlEscaped());
    }
}

QString FaultBanner::text() const {
    return message_->text();
}

}  // namespace talus::ui
