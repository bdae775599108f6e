#pragma once
// The whole session on one strip: each exercise a block, each invalid stretch a red band over it, and the
// playback position as a line. A click on a red band selects that violation (the composer then says which
// limit, by how much and what to change); a click elsewhere asks to move the playback there. With the focus,
// the arrow keys go from one band to the next.
#include <QString>
#include <QVector>
#include <QWidget>

namespace talus::ui {

struct TimelineExercise {
    QString label;
    double start_s = 0.0;
    double end_s = 0.0;
};

struct TimelineViolation {
    double start_s = 0.0;
    double end_s = 0.0;
    QString summary;  // shown as the band's tooltip
};

class SessionTimeline : public QWidget {
    Q_OBJECT
  public:
    explicit SessionTimeline(QWidget* parent = nullptr);

    void set_session(double duration_s, QVector<TimelineExercise> exercises,
                     QVector<TimelineViolation> violations);
    void set_playback_time(double time_s);
    void set_selected_violation(int index);

    double duration_s() const { return duration_s_; }
    int violation_count() const { return violations_.size(); }
    int selected_violation() const { return selected_violation_; }
    /// What the band of a violation says when pointed at (its tooltip).
    QString violation_summary(int index) const {
        return index >= 0 && index < violations_.size() ? violations_[index].summary : QString();
    }
    /// Where on the strip a violation's band is drawn (for tests and for the tooltip).
    QRect violation_rect(int index) const;

    QSize sizeHint() const override { return {600, 64}; }
    QSize minimumSizeHint() const override { return {200, 48}; }

  signals:
    void violation_clicked(int index);
    void time_clicked(double time_s);

  protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    /// Left and Right (Up, Down, Home, End) choose an invalid stretch, as a click on its band does.
    void keyPressEvent(QKeyEvent* event) override;
    bool event(QEvent* event) override;
    void changeEvent(QEvent* event) override;

  private:
    /// The strip's own words in the current language (the exercises' and violations' come from the composer).
    void retranslate();
    QRect strip_rect() const;
    int x_of(double time_s) const;
    double time_at(int x) const;
    int violation_at(const QPoint& point) const;

    double duration_s_ = 0.0;
    double playback_time_s_ = 0.0;
    int selected_violation_ = -1;
    QVector<TimelineExercise> exercises_;
    QVector<TimelineViolation> violations_;
};

}  // namespace talus::ui
