#include "shell/keyboard_help.hpp"

#include <QDialogButtonBox>
#include <QEvent>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableView>
#include <QVBoxLayout>

#include "shell/key_binding_table_model.hpp"

namespace talus::ui {

KeyboardHelp::KeyboardHelp(QWidget* parent)
    : QDialog(parent),
      model_(new KeyBindingTableModel(this)),
      intro_(new QLabel(this)),
      table_(new QTableView(this)) {
    setObjectName(QStringLiteral("keyboard_help"));
    intro_->setWordWrap(true);
    table_->setModel(model_);
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->setTabKeyNavigation(false);  // Tab goes on to Close
    table_->verticalHeader()->hide();
    table_->horizontalHeader()->setSectionResizeMode(KeyBindingTableModel::kScreen,
                                                     QHeaderView::ResizeToContents);
    table_->horizontalHeader()->setSectionResizeMode(KeyBindingTableModel::kKeys,
                                                     QHeaderView::ResizeToContents);
    table_->horizontalHeader()->setStretchLastSection(true);
    table_->setWordWrap(true);
    buttons_ = new QDialogButtonBox(QDialogButtonBox::Close, this);
    connect(buttons_, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(intro_);
    layout->addWidget(table_, 1);
    layout->addWidget(buttons_);
    resize(760, 620);
    retranslate();
}

void KeyboardHelp::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) {
        retranslate();
    }
    QDialog::changeEvent(event);
}

void KeyboardHelp::retranslate() {
    setWindowTitle(tr("Keyboard"));
    intro_->setText(tr(
        "Every action has a key. A screen's keys work while that screen is shown; Tab and Shift+Tab move "
        "between fields and buttons, Space or Enter presses the button that has the focus, and an underlined "
        "letter with Alt presses that button."));
    // Qt's own word for Close comes with translations the console does not ship.
    buttons_->button(QDialogButtonBox::Close)->setText(tr("Close"));
    model_->retranslate();
}

}  // namespace talus::ui
