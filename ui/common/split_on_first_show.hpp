#pragma once
// Shares a splitter's width (or height) out in given proportions the first time it is shown. Sizes given
// while a screen is hidden in a tab count only as minimums: Qt sizes the hidden screen from its contents,
// and its layout catches up with the real size when it is first shown. After that first share the
// splitter keeps its proportions as the window is resized, and the clinician's own dragging is left alone.
#include <QList>

class QSplitter;

namespace talus::ui {

/// `proportions`: one number per splitter pane, e.g. {1, 2} gives the second pane twice the first's share.
void split_on_first_show(QSplitter& splitter, QList<int> proportions);

}  // namespace talus::ui
