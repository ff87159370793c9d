// The values of a typed option with the names the command line, job files and messages use:
// one table per option kind, so "dx" means GreenConvention::kDirectX in every front end and
// every message names a value as the user typed it.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace meso {

template <class T>
struct Named {
    T value;
    std::string name;
};

template <class T>
using NamedValues = std::vector<Named<T>>;

// The name of `value` in `table` (the first, where two names mean one value), or "".
template <class T>
const std::string& nameOf(const NamedValues<T>& table, const T& value) {
    static const std::string none;
    for (const Named<T>& n : table)
        if (n.value == value) return n.name;
    return none;
}

// The value named `name`, or nullopt.
template <class T>
std::optional<T> valueNamed(const NamedValues<T>& table, std::string_view name) {
    for (const Named<T>& n : table)
        if (n.name == name) return n.value;
    return std::nullopt;
}

template <class T>
std::vector<std::string> namesOf(const NamedValues<T>& table) {
    std::vector<std::string> names;
    for (const Named<T>& n : table) names.push_back(n.name);
    return names;
}

// A table of values from a module's names and its parser for them.
template <class T, class Parse>
NamedValues<T> namedValues(const std::vector<std::string>& names, Parse parse) {
    NamedValues<T> table;
    for (const std::string& name : names) table.push_back({*parse(name), name});
    return table;
}

// `table` with `none` in front standing for no value ("auto": the job decides, "same": as the
// input is).
template <class T>
NamedValues<std::optional<T>> withNone(std::string none, const NamedValues<T>& table) {
    NamedValues<std::optional<T>> out{{std::nullopt, std::move(none)}};
    for (const Named<T>& n : table) out.push_back({n.value, n.name});
    return out;
}

} // namespace meso
