#include "common/run_table.hpp"

#include <QHeaderView>

namespace talus::ui {

RunTable::RunTable(std::initializer_list<RunTableModel::Column> hidden, QWidget* parent)
    : QTableView(parent), model_(new RunTableModel(this)) {
    setModel(model_);
    verticalHeader()->hide();
    setEditTriggers(QAbstractItemView::NoEditTriggers);
    setSelectionBehavior(QAbstractItemView::SelectRows);
    setSelectionMode(QAbstractItemView::SingleSelection);
    setWordWrap(false);
    setTabKeyNavigation(false);  // arrows move in the table; Tab goes on to the next control
    horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    horizontalHeader()->setSectionResizeMode(RunTableModel::kPlan, QHeaderView::Stretch);
    for (const RunTableModel::Column column : hidden) {
        setColumnHidden(column, true);
    }
    connect(selectionModel(), &QItemSelectionModel::currentRowChanged, this,
            [this](const QModelIndex& current) {
                if (!quiet_ && current.isValid()) {
                    emit run_chosen(model_->run(current.row()).id);
                }
            });
    // A double click, or Enter on the chosen run.
    connect(this, &QTableView::activated, this,
            [this](const QModelIndex& index) { emit run_activated(model_->run(index.row()).id); });
}

void RunTable::set_runs(std::vector<sessions::RunRecord> runs, std::optional<std::int64_t> run_in_progress) {
    const std::optional<std::int64_t> current = current_run_id();
    quiet_ = true;
    model_->set_runs(std::move(runs), run_in_progress);
    if (current) {
        show_run(*current);
    }
    quiet_ = false;
}

std::optional<std::int64_t> RunTable::current_run_id() const {
    const QModelIndex current = currentIndex();
    if (!current.isValid()) {
        return std::nullopt;
    }
    return model_->run(current.row()).id;
}

bool RunTable::show_run(std::int64_t run_id) {
    const int row = model_->row_of(run_id);
    if (row < 0) {
        return false;
    }
    const bool was_quiet = quiet_;
    quiet_ = true;
    setCurrentIndex(model_->index(row, RunTableModel::kStarted));
    quiet_ = was_quiet;
    return true;
}

}  // namespace talus::ui
