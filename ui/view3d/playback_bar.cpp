#include "view3d/playback_bar.hpp"

#include <array>
#include <cmath>

#include <QComboBox>
#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSlider>
#include <QStyle>

#include "common/key_bindings.hpp"
#include "view3d/pose_playback.hpp"

namespace talus::ui {

namespace {
constexpr int kSliderStepsPerSecond = 10;
constexpr std::array<double, 7> kSpeeds{0.25, 0.5, 1.0, 2.0, 4.0, 8.0, 16.0};
}  // namespace

QString format_playback_time(double time_s) {
    const auto total = static_cast<long long>(std::floor(std::max(time_s, 0.0)));
    return QStringLiteral("%1:%2").arg(total / 60).arg(total % 60, 2, 10, QLatin1Char('0'));
}

PlaybackBar::PlaybackBar(PosePlayback* playback, QWidget* parent)
    : QWidget(parent),
      playback_(playback),
      play_(new QPushButton(this)),
      scrubber_(new QSlider(Qt::Horizontal, this)),
      time_(new QLabel(this)),
      speed_(new QComboBox(this)) {
    auto* row = new QHBoxLayout(this);
    row->setContentsMargins(0, 0, 0, 0);
    play_->setObjectName(QStringLiteral("play_button"));
    bind_keys(*play_, KeyAction::kPlayPause);
    scrubber_->setObjectName(QStringLiteral("scrubber"));
    for (double speed : kSpeeds) {
        speed_->addItem(QString(), speed);  // worded in retranslate()
    }
    speed_->setCurrentIndex(2);
    row->addWidget(play_);
    row->addWidget(scrubber_, 1);
    row->addWidget(time_);
    row->addWidget(speed_);

    connect(play_, &QPushButton::clicked, this,
            [this] { playback_->playing() ? playback_->pause() : playback_->play(); });
    connect(playback_, &PosePlayback::playing_changed, this, &PlaybackBar::show_play_state);
    // The playback's own progress moves the slider with its signals blocked, so this is the user alone.
    connect(scrubber_, &QSlider::valueChanged, this,
            [this](int value) { playback_->seek(static_cast<double>(value) / kSliderStepsPerSecond); });
    connect(speed_, &QComboBox::currentIndexChanged, this,
            [this] { playback_->set_speed(speed_->currentData().toDouble()); });
    connect(playback_, &PosePlayback::position_changed, this, &PlaybackBar::show_position);
    connect(playback_, &PosePlayback::samples_changed, this, &PlaybackBar::show_duration);
    show_duration(playback_->duration_s());
    retranslate();
}

void PlaybackBar::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) {
        retranslate();
    }
    QWidget::changeEvent(event);
}

void PlaybackBar::retranslate() {
    show_play_state();
    scrubber_->setToolTip(tr("Drag to move through the session"));
    for (int i = 0; i < speed_->count(); ++i) {
        speed_->setItemText(i, tr("%1×").arg(speed_->itemData(i).toDouble()));
    }
    speed_->setToolTip(tr("Playback speed"));
    show_position(playback_->position_s());
}

void PlaybackBar::show_play_state() {
    const bool playing = playback_->playing();
    play_->setIcon(style()->standardIcon(playing ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
    play_->setText(playing ? tr("Pause") : tr("Play"));
}

void PlaybackBar::show_duration(double duration_s) {
    scrubber_->setRange(0, static_cast<int>(std::ceil(duration_s * kSliderStepsPerSecond)));
    setEnabled(!playback_->empty());
    show_position(playback_->position_s());
}

void PlaybackBar::show_position(double time_s) {
    if (!scrubber_->isSliderDown()) {
        const QSignalBlocker quiet(scrubber_);
        scrubber_->setValue(static_cast<int>(std::lround(time_s * kSliderStepsPerSecond)));
    }
    time_->setText(
        tr("%1 / %2").arg(format_playback_time(time_s), format_playback_time(playback_->duration_s())));
}

}  // namespace talus::ui
