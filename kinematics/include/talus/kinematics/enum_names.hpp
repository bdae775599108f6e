#pragma once
// The names an enum's values have in files, in the database, on the wire and in the CLI's JSON: one table per
// enum, read both ways. Every layer needs such tables, so the template lives in the lowest library; it is
// plain C++ (no Eigen), kinematics only happens to be where everything else can include it from.
#include <array>
#include <cstddef>
#include <optional>
#include <string_view>
#include <utility>

namespace talus {

template <typename Enum, std::size_t N>
struct EnumNames {
    std::array<std::pair<Enum, std::string_view>, N> entries;

    /// "unknown" for a value the table does not list (a value cast from a number read elsewhere).
    constexpr std::string_view name(Enum value) const {
        for (const auto& [known, name] : entries) {
            if (known == value) {
                return name;
            }
        }
        return "unknown";
    }

    constexpr std::optional<Enum> from_name(std::string_view name) const {
        for (const auto& [value, known] : entries) {
            if (known == name) {
                return value;
            }
        }
        return std::nullopt;
    }
};

}  // namespace talus
