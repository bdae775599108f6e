#include "composer/session_timeline.hpp"

#include <algorithm>
#include <cmath>

#include <QHelpEvent>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QToolTip>

#include "common/exercise_wording.hpp"

namespace talus::ui {

namespace {

// Bands narrower than this would be invisible in a 30-minute plan; widen them so every one can be clicked.
constexpr int kMinimumBandWidthPx = 4;
constexpr int kMarginPx = 4;

}  // namespace

SessionTimeline::SessionTimeline(QWidget* parent) : QWidget(parent) {
    setMouseTracking(true);
    setFocusPolicy(Qt::StrongFocus);  // Left and Right go from one invalid stretch to the next
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
    setMinimumHeight(minimumSizeHint().height());
    retranslate();
}

void SessionTimeline::retranslate() {
    setAccessibleName(tr("Session timeline"));
    update();  // the strip's labels are painted
}

void SessionTimeline::set_session(double duration_s, QVector<TimelineExercise> exercises,
                                  QVector<TimelineViolation> violations) {
    duration_s_ = std::max(0.0, duration_s);
    exercises_ = std::move(exercises);
    violations_ = std::move(violations);
    if (selected_violation_ >= violations_.size()) {
        selected_violation_ = -1;
    }
    update();
}

void SessionTimeline::set_playback_time(double time_s) {
    playback_time_s_ = std::clamp(time_s, 0.0, duration_s_);
    update();
}

void SessionTimeline::set_selected_violation(int index) {
    selected_violation_ = (index >= 0 && index < violations_.size()) ? index : -1;
    update();
}

QRect SessionTimeline::strip_rect() const {
    return rect().adjusted(kMarginPx, kMarginPx, -kMarginPx, -kMarginPx - fontMetrics().height());
}

int SessionTimeline::x_of(double time_s) const {
    const QRect strip = strip_rect();
    if (duration_s_ <= 0.0) {
        return strip.left();
    }
    return strip.left() + static_cast<int>(std::lround(time_s / duration_s_ * strip.width()));
}

double SessionTimeline::time_at(int x) const {
    const QRect strip = strip_rect();
    if (strip.width() <= 0) {
        return 0.0;
    }
    return std::clamp(static_cast<double>(x - strip.left()) / strip.width(), 0.0, 1.0) * duration_s_;
}

QRect SessionTimeline::violation_rect(int index) const {
    if (index < 0 || index >= violations_.size()) {
        return {};
    }
    const QRect strip = strip_rect();
    const TimelineViolation& violation = violations_[index];
    const int left = x_of(violation.start_s);
    const int width = std::max(kMinimumBandWidthPx, x_of(violation.end_s) - left);
    return {std::min(left, strip.right() - kMinimumBandWidthPx), strip.top(), width, strip.height()};
}

int SessionTimeline::violation_at(const QPoint& point) const {
    // The selected band first, then the latest drawn (topmost) one.
    if (violation_rect(selected_violation_).contains(point)) {
        return selected_violation_;
    }
    for (int index = static_cast<int>(violations_.size()) - 1; index >= 0; --index) {
        if (violation_rect(index).contains(point)) {
            return index;
        }
    }
    return -1;
}

void SessionTimeline::paintEvent(QPaintEvent*) {
    QPainter painter(this);
    const QRect strip = strip_rect();
    painter.fillRect(strip, palette().color(QPalette::Base));
    if (duration_s_ <= 0.0) {
        painter.setPen(palette().color(QPalette::PlaceholderText));
        painter.drawText(strip, Qt::AlignCenter, tr("No exercises yet"));
        return;
    }
    const QColor block_colours[2] = {QColor(0xcf, 0xe3, 0xf4), QColor(0xb3, 0xd1, 0xea)};
    for (int index = 0; index < exercises_.size(); ++index) {
        const TimelineExercise& exercise = exercises_[index];
        const QRect block(QPoint(x_of(exercise.start_s), strip.top() + strip.height() / 3),
                          QPoint(x_of(exercise.end_s), strip.bottom()));
        painter.fillRect(block, block_colours[index % 2]);
        painter.setPen(QColor(0x33, 0x44, 0x55));
        painter.drawText(block.adjusted(3, 0, -3, 0), Qt::AlignVCenter | Qt::AlignLeft | Qt::TextSingleLine,
                         fontMetrics().elidedText(exercise.label, Qt::ElideRight, block.width() - 6));
    }
    for (int index = 0; index < violations_.size(); ++index) {
        const bool selected = index == selected_violation_;
        painter.fillRect(violation_rect(index),
                         selected ? QColor(0xb0, 0x00, 0x20) : QColor(0xe5, 0x39, 0x35));
    }
    if (selected_violation_ >= 0) {
        painter.setPen(QPen(Qt::black, 2));
        painter.drawRect(violation_rect(selected_violation_).adjusted(0, 0, -1, -1));
    }
    if (hasFocus()) {
        painter.setPen(QPen(palette().color(QPalette::Highlight), 1, Qt::DashLine));
        painter.drawRect(rect().adjusted(0, 0, -1, -1));
    }
    const int cursor_x = x_of(playback_time_s_);
    painter.setPen(QPen(QColor(0x10, 0x10, 0x10), 2));
    painter.drawLine(cursor_x, strip.top() - 2, cursor_x, strip.bottom() + 2);

    painter.setPen(palette().color(QPalette::WindowText));
    const QRect labels(strip.left(), strip.bottom() + 2, strip.width(), fontMetrics().height());
    painter.drawText(labels, Qt::AlignLeft, clock_text(0.0));
    painter.drawText(labels, Qt::AlignRight, clock_text(duration_s_));
    painter.drawText(labels, Qt::AlignHCenter,
                     violations_.isEmpty() ? tr("every pose valid")
                                           : tr("%n invalid stretch(es)", "", violations_.size()));
}

void SessionTimeline::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) {
        retranslate();
    }
    QWidget::changeEvent(event);
}

void SessionTimeline::keyPressEvent(QKeyEvent* event) {
    if (violations_.isEmpty()) {
        QWidget::keyPressEvent(event);
        return;
    }
    const int last = static_cast<int>(violations_.size()) - 1;
    int wanted = -1;
    switch (event->key()) {
        case Qt::Key_Right:
        case Qt::Key_Down:
            wanted = selected_violation_ < 0 ? 0 : std::min(selected_violation_ + 1, last);
            break;
        case Qt::Key_Left:
        case Qt::Key_Up:
            wanted = selected_violation_ < 0 ? last : std::max(selected_violation_ - 1, 0);
            break;
        case Qt::Key_Home:
            wanted = 0;
            break;
        case Qt::Key_End:
            wanted = last;
            break;
        default:
            QWidget::keyPressEvent(event);
            return;
    }
    set_selected_violation(wanted);
    emit violation_clicked(wanted);
}

void SessionTimeline::mousePressEvent(QMouseEvent* event) {
    if (event->button() != Qt::LeftButton) {
        return;
    }
    const QPoint point = event->position().toPoint();
    const int index = violation_at(point);
    if (index >= 0) {
        set_selected_violation(index);
        emit violation_clicked(index);
        return;
    }
    if (duration_s_ > 0.0) {
        emit time_clicked(time_at(point.x()));
    }
}

bool SessionTimeline::event(QEvent* event) {
    if (event->type() == QEvent::ToolTip) {
        auto* help = static_cast<QHelpEvent*>(event);
        const int index = violation_at(help->pos());
        if (index >= 0) {
            QToolTip::showText(help->globalPos(), violations_[index].summary, this);
        } else if (duration_s_ > 0.0) {
            QToolTip::showText(help->globalPos(), clock_text(time_at(help->pos().x())), this);
        } else {
            QToolTip::hideText();
        }
        return true;
    }
    return QWidget::event(event);
}

}  // namespace talus::ui
