#pragma once
// Texts that depend on state (a status line, a verdict, a banner) are kept as the function that words them
// (clinic::Wording), not as the words: when the language changes, the widget calls it again and the same
// state is said in the new language.
#include <utility>

#include <QLabel>
#include <QString>

#include "talus/clinic/wording.hpp"

namespace talus::ui {

using clinic::fixed_wording;
using clinic::Wording;

/// A label that shows a Wording and words it again on reword().
class WordedLabel {
  public:
    explicit WordedLabel(QLabel* label = nullptr) : label_(label) {}

    void show(Wording wording) {
        wording_ = std::move(wording);
        reword();
    }
    void clear() { show({}); }
    void reword() const {
        if (label_ != nullptr) {
            label_->setText(wording_ ? wording_() : QString());
        }
    }
    QLabel* label() const { return label_; }

  private:
    QLabel* label_;
    Wording wording_;
};

}  // namespace talus::ui
