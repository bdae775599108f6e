#include "talus/ui/fault_banner.hpp"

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
    dismiss_ = new QPushButton(tr("Dismiss"), this);
    dismiss_->setFocusPolicy(Qt::NoFocus);
    auto* layout = new QHBoxLayout(this);
    layout->addWidget(message_, 1);
    layout->addWidget(dismiss_, 0, Qt::AlignTop);
    connect(dismiss_, &QPushButton::clicked, this, &QWidget::hide);
    hide();
}

void FaultBanner::set_colours(const QColor& background, const QColor& border) {
    setStyleSheet(QStringLiteral("#faultBanner { background: %1; border: 2px solid %2; border-radius: 4px; }"
                                 "#faultBanner QLabel { color: #1a1a1a; }")
                      .arg(background.name(), border.name()));
}

void FaultBanner::show_fault(const QString& what_happened, const QString& what_was_kept) {
    set_colours(QColor(0xfd, 0xe0, 0xdc), QColor(0xc6, 0x28, 0x28));
    message_->setText(
        QStringLiteral("<b>%1</b><br>%2").arg(what_happened.toHtmlEscaped(), what_was_kept.toHtmlEscaped()));
    show();
}

void FaultBanner::show_notice(const QString& message) {
    set_colours(QColor(0xff, 0xf4, 0xce), QColor(0xc9, 0x9a, 0x06));
    message_->setText(message.toHtmlEscaped());
    show();
}

QString FaultBanner::text() const {
    return message_->text();
}

}  // namespace talus::ui
