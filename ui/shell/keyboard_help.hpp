#pragma once
// Help -> Keyboard: every key of the console, from the table the buttons take their keys from.
#include <QDialog>

class QDialogButtonBox;
class QLabel;
class QTableView;

namespace talus::ui {

class KeyBindingTableModel;

class KeyboardHelp : public QDialog {
    Q_OBJECT
  public:
    explicit KeyboardHelp(QWidget* parent = nullptr);

    QTableView* table() const { return table_; }
    KeyBindingTableModel* model() const { return model_; }

  protected:
    void changeEvent(QEvent* event) override;

  private:
    void retranslate();

    KeyBindingTableModel* model_;
    QLabel* intro_;
    QTableView* table_;
    QDialogButtonBox* buttons_ = nullptr;
};

}  // namespace talus::ui
