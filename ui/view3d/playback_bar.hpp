#pragma once
// Play/pause, a scrub slider, the time and the speed, for one PosePlayback.
#include <QWidget>

class QComboBox;
class QLabel;
class QPushButton;
class QSlider;

namespace talus::ui {

class PosePlayback;

class PlaybackBar : public QWidget {
    Q_OBJECT
  public:
    explicit PlaybackBar(PosePlayback* playback, QWidget* parent = nullptr);

    QPushButton* play_button() const { return play_; }
    QSlider* scrubber() const { return scrubber_; }
    QComboBox* speed_box() const { return speed_; }

  protected:
    void changeEvent(QEvent* event) override;

  private:
    /// Sets every text of the bar in the current language.
    void retranslate();
    void show_play_state();
    void show_position(double time_s);
    void show_duration(double duration_s);

    PosePlayback* playback_;
    QPushButton* play_;
    QSlider* scrubber_;
    QLabel* time_;
    QComboBox* speed_;
};

/// "1:05 / 30:00" style time, minutes and seconds.
QString format_playback_time(double time_s);

}  // namespace talus::ui
