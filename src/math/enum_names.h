// An enum's names as one table: the name each value prints as, and the value each name reads as.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string_view>
#include <utility>

namespace rotlab {

template <class Enum, std::size_t N>
using EnumNames = std::array<std::pair<Enum, std::string_view>, N>;

// The name `names` gives `value`; `unknown` for a value the table leaves out.
template <class Enum, std::size_t N>
constexpr std::string_view nameOf(const EnumNames<Enum, N>& names, Enum value, std::string_view unknown = "?") {
    for (const auto& [v, name] : names)
        if (v == value) return name;
    return unknown;
}

// The value named exactly `name` (case-sensitive); nullopt for any other name.
template <class Enum, std::size_t N>
constexpr std::optional<Enum> valueNamed(const EnumNames<Enum, N>& names, std::string_view name) {
    for (const auto& [value, n] : names)
        if (n == name) return value;
    return std::nullopt;
}

}  // namespace rotlab
