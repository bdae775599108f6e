#pragma once
// Reading a plan file's text, with a message that names the file when it cannot be read.
#include <QString>

namespace talus::clinic {

/// Fills `text` with the file's contents (UTF-8); returns why it cannot be read, or an empty string.
QString read_plan_file(const QString& path, QString& text);

}  // namespace talus::clinic
