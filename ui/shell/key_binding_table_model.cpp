#include "shell/key_binding_table_model.hpp"

#include "common/key_bindings.hpp"

namespace talus::ui {

KeyBindingTableModel::KeyBindingTableModel(QObject* parent) : QAbstractTableModel(parent) {}

int KeyBindingTableModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : static_cast<int>(key_bindings().size());
}

int KeyBindingTableModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : kColumnCount;
}

QVariant KeyBindingTableModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() >= rowCount() || role != Qt::DisplayRole) {
        return {};
    }
    const KeyBinding& binding = key_bindings()[static_cast<std::size_t>(index.row())];
    switch (index.column()) {
        case kScreen:
            return screen_text(binding);
        case kKeys:
            return keys_text(binding);
        case kWhat:
            return what_text(binding);
        default:
            return {};
    }
}

QVariant KeyBindingTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole) {
        return {};
    }
    switch (section) {
        case kScreen:
            return tr("Where");
        case kKeys:
            return tr("Keys");
        case kWhat:
            return tr("What it does");
        default:
            return {};
    }
}

void KeyBindingTableModel::retranslate() {
    emit headerDataChanged(Qt::Horizontal, 0, kColumnCount - 1);
    if (rowCount() > 0) {
        emit dataChanged(index(0, 0), index(rowCount() - 1, kColumnCount - 1));
    }
}

}  // namespace talus::ui
