#pragma once
// The console's key table (common/key_bindings) as rows for Help -> Keyboard: where, keys, what. Read from
// the table the buttons take their keys from, so the list says what the keys do.
#include <QAbstractTableModel>

namespace talus::ui {

class KeyBindingTableModel : public QAbstractTableModel {
    Q_OBJECT
  public:
    enum Column { kScreen, kKeys, kWhat, kColumnCount };

    explicit KeyBindingTableModel(QObject* parent = nullptr);

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;
    /// The words are looked up when shown: after a change of language, say so to the views.
    void retranslate();
};

}  // namespace talus::ui
