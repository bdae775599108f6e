#pragma once
// A row of buttons that wraps onto the next line when the window is too narrow for it, instead of making
// the whole window wider: the clinic's 1280x800 screens, and the longer Spanish words, fit.
#include <QLayout>
#include <QList>

namespace talus::ui {

class FlowLayout : public QLayout {
  public:
    explicit FlowLayout(QWidget* parent = nullptr, int spacing = 6);
    ~FlowLayout() override;
    FlowLayout(const FlowLayout&) = delete;
    FlowLayout& operator=(const FlowLayout&) = delete;

    /// Space before the next widget on the same line (a gap between groups of buttons); none after a wrap.
    void add_gap(int width);

    void addItem(QLayoutItem* item) override;
    int count() const override { return static_cast<int>(items_.size()); }
    QLayoutItem* itemAt(int index) const override { return items_.value(index); }
    QLayoutItem* takeAt(int index) override;
    Qt::Orientations expandingDirections() const override { return {}; }
    bool hasHeightForWidth() const override { return true; }
    int heightForWidth(int width) const override;
    /// The widest item alone: narrower than that nothing fits.
    QSize minimumSize() const override;
    /// Everything on one line.
    QSize sizeHint() const override;
    void setGeometry(const QRect& rect) override;

  private:
    /// Places the items within `rect` (or only measures when `place` is false); the height used.
    int arrange(const QRect& rect, bool place) const;

    QList<QLayoutItem*> items_;
};

}  // namespace talus::ui
