#pragma once
// Texts that depend on state (a refusal, a banner, a status line) are kept as the function that words them,
// not as the words: when the language changes, whoever shows one calls it again and the same state is said
// in the new language. A text that came from elsewhere already worded (a library's error message, a name)
// is kept as it is.
#include <functional>
#include <utility>

#include <QString>

namespace talus::clinic {

using Wording = std::function<QString()>;

/// A text that reads the same in every language.
inline Wording fixed_wording(QString text) {
    return [text = std::move(text)] { return text; };
}

}  // namespace talus::clinic
