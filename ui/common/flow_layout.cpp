#include "common/flow_layout.hpp"

#include <algorithm>
#include <utility>

#include <QSpacerItem>
#include <QWidget>

namespace talus::ui {

FlowLayout::FlowLayout(QWidget* parent, int spacing) : QLayout(parent) {
    setSpacing(spacing);
    setContentsMargins(0, 0, 0, 0);
}

FlowLayout::~FlowLayout() {
    while (QLayoutItem* item = takeAt(0)) {
        delete item;
    }
}

void FlowLayout::add_gap(int width) {
    addItem(new QSpacerItem(width, 0, QSizePolicy::Fixed, QSizePolicy::Minimum));
}

void FlowLayout::addItem(QLayoutItem* item) {
    items_.append(item);
}

QLayoutItem* FlowLayout::takeAt(int index) {
    return index >= 0 && index < items_.size() ? items_.takeAt(index) : nullptr;
}

int FlowLayout::heightForWidth(int width) const {
    return arrange(QRect(0, 0, width, 0), false);
}

QSize FlowLayout::minimumSize() const {
    QSize size;
    for (const QLayoutItem* item : items_) {
        size = size.expandedTo(item->minimumSize());
    }
    const QMargins margins = contentsMargins();
    return size + QSize(margins.left() + margins.right(), margins.top() + margins.bottom());
}

QSize FlowLayout::sizeHint() const {
    int width = 0;
    int height = 0;
    for (const QLayoutItem* item : items_) {
        if (item->isEmpty()) {
            continue;
        }
        width += item->sizeHint().width() + (width > 0 ? spacing() : 0);
        height = std::max(height, item->sizeHint().height());
    }
    const QMargins margins = contentsMargins();
    return {width + margins.left() + margins.right(), height + margins.top() + margins.bottom()};
}

void FlowLayout::setGeometry(const QRect& rect) {
    QLayout::setGeometry(rect);
    arrange(rect, true);
}

int FlowLayout::arrange(const QRect& rect, bool place) const {
    const QRect area = rect.marginsRemoved(contentsMargins());
    int x = area.x();
    int y = area.y();
    int line_height = 0;
    // The items of the line being filled, placed once its height is known: centred on the line, so that
    // a label sits level with the buttons beside it.
    QList<std::pair<QLayoutItem*, int>> line;
    const auto place_line = [&] {
        if (place) {
            for (const auto& [item, left] : line) {
                const QSize size = item->sizeHint();
                item->setGeometry(QRect(QPoint(left, y + (line_height - size.height()) / 2), size));
            }
        }
        line.clear();
    };
    for (QLayoutItem* item : items_) {
        if (item->isEmpty()) {
            continue;
        }
        const bool gap = item->spacerItem() != nullptr;
        const QSize size = item->sizeHint();
        const bool line_start = x == area.x();
        if (gap && line_start) {
            continue;  // a gap means nothing at the start of a line
        }
        const int step = line_start ? 0 : spacing();
        if (!line_start && x + step + size.width() > area.right() + 1) {
            place_line();
            x = area.x();
            y += line_height + spacing();
            line_height = 0;
            if (gap) {
                continue;
            }
        } else {
            x += step;
        }
        line.append({item, x});
        x += size.width();
        line_height = std::max(line_height, size.height());
    }
    place_line();
    const QMargins margins = contentsMargins();
    return y + line_height - rect.y() + margins.bottom();
}

}  // namespace talus::ui
