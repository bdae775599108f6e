#pragma once
// The one JSON reader behind plan files and device profiles (both are read by people's hands and by
// fuzzers): a document is refused, with a message in our own words, when it is not UTF-8, is not JSON,
// nests deeper than a bound, is larger than a bound, has more values than a bound, or repeats a key in an
// object (nlohmann would keep the last one silently). Nesting is counted while the text is read, before
// anything recurses over the document. Includers link nlohmann_json themselves.
#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace talus::kinematics {

struct JsonLimits {
    int max_depth = 64;                        // nested arrays and objects
    std::size_t max_bytes = 16 * 1024 * 1024;  // of text
    std::size_t max_values = 1'000'000;        // every value in the document, containers included
};

/// What is wrong with a document and where. path() is the JSON path of the member at fault
/// ("exercises[2].hold_s"; "" for the document as a whole); what() is the message alone, without the path.
class JsonReadError : public std::runtime_error {
  public:
    JsonReadError(std::string path, const std::string& message)
        : std::runtime_error(message), path_(std::move(path)) {}
    const std::string& path() const { return path_; }

  private:
    std::string path_;
};

/// The document in text; throws JsonReadError for any of the faults above. Never lets a library exception
/// out.
nlohmann::json parse_strict(std::string_view text, const JsonLimits& limits = {});

/// A short description of a value for messages: "a string", "the number 12.5", "an array of 3 values".
/// Never the whole value (it may be huge or deep).
std::string describe_json_value(const nlohmann::json& value);

/// Text from a document as a message may quote it: at most 60 bytes (cut on a character boundary, "..."
/// after), control characters escaped (\x0a).
std::string json_text_excerpt(std::string_view text);

/// "exercises[2]" + "hold_s" -> "exercises[2].hold_s"; "" + "name" -> "name".
std::string json_member_path(const std::string& object_path, const std::string& key);

}  // namespace talus::kinematics
