#include "common/split_on_first_show.hpp"

#include <QEvent>
#include <QSplitter>
#include <QTimer>

namespace talus::ui {

namespace {

/// Watches the splitter for its first Show event, shares it out, and goes.
class FirstShowSplit : public QObject {
  public:
    FirstShowSplit(QSplitter& splitter, QList<int> proportions)
        : QObject(&splitter), splitter_(splitter), proportions_(std::move(proportions)) {
        splitter.installEventFilter(this);
    }

  protected:
    bool eventFilter(QObject* watched, QEvent* event) override {
        if (watched == &splitter_ && event->type() == QEvent::Show) {
            splitter_.removeEventFilter(this);
            // A child is shown before its parents have laid it out (a splitter inside a splitter is sized
            // by the outer one after this event): share it out once everything shown has its geometry.
            QTimer::singleShot(0, this, [this] {
                share_out();
                deleteLater();
            });
        }
        return false;
    }

  private:
    /// setSizes takes pixels: proportions that do not add up to the splitter's length are not scaled but
    /// grown by the panes' stretch, so they are turned into pixels here.
    void share_out() {
        const int length = splitter_.orientation() == Qt::Horizontal ? splitter_.width() : splitter_.height();
        const int handles = splitter_.handleWidth() * (static_cast<int>(proportions_.size()) - 1);
        double total = 0.0;
        for (const int share : proportions_) {
            total += share;
        }
        if (total <= 0.0 || length <= handles) {
            return;
        }
        QList<int> pixels;
        for (const int share : proportions_) {
            pixels << static_cast<int>((length - handles) * share / total);
        }
        splitter_.setSizes(pixels);
    }

    QSplitter& splitter_;
    QList<int> proportions_;
};

}  // namespace

void split_on_first_show(QSplitter& splitter, QList<int> proportions) {
    new FirstShowSplit(splitter, std::move(proportions));
}

}  // namespace talus::ui
