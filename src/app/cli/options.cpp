#include "app/cli/options.h"

#include "app/cli/cli_args.h"

#include <algorithm>

namespace rotlab::app {

std::string flagInMessage(std::string_view command, std::string_view flag) {
    return command.empty() ? std::string(flag) : std::string(command) + " " + std::string(flag);
}

void GivenOptions::add(std::string_view canonical, std::string_view spelled) {
    if (!given_.emplace(canonical).second)
        throw UsageError(flagInMessage(command_, spelled) + ": given more than once");
}

namespace {

const OptionRow* findRow(const OptionTable& table, std::string_view flag) {
    for (const OptionRow& row : table.rows) {
        if (row.flag == flag || std::find(row.aliases.begin(), row.aliases.end(), flag) != row.aliases.end()) return &row;
    }
    return nullptr;
}

// Whether `argument` is an option (for a table with positionals: "--..." or a row's spelling).
bool isOption(const OptionTable& table, std::string_view argument) {
    return !table.positional || argument.starts_with("--") || findRow(table, argument) != nullptr;
}

// The help row `argument` spells, if any.
const OptionRow* helpRow(const OptionTable& table, std::string_view argument) {
    const OptionRow* row = findRow(table, argument);
    return row != nullptr && row->help ? row : nullptr;
}

}  // namespace

GivenOptions parseOptions(const OptionTable& table, const std::vector<std::string>& args) {
    GivenOptions given(table.command);
    if (table.helpAnywhere) {
        for (const std::string& argument : args) {
            if (const OptionRow* row = helpRow(table, argument)) {
                row->apply(argument, "");
                return given;
            }
        }
    }
    bool help = false;
    bool onlyValuesFollow = false;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& argument = args[i];
        if (table.positional && (onlyValuesFollow || !isOption(table, argument))) {
            table.positional(argument);
            continue;
        }
        if (table.positional && argument == "--") {
            onlyValuesFollow = true;
            continue;
        }
        const std::size_t equals = table.valueAfterEquals ? argument.find('=') : std::string::npos;
        const std::string flag = argument.substr(0, equals);
        const OptionRow* row = findRow(table, flag);
        if (row == nullptr) throw UsageError(table.unknownOption(flag));
        if (equals != std::string::npos && !row->takesValue)
            throw UsageError(flagInMessage(table.command, flag) + ": takes no value");
        if (!row->repeatable || !given.contains(row->flag)) given.add(row->flag, flag);
        help = help || row->help;
        if (!row->takesValue) {
            row->apply(flag, "");
            continue;
        }
        std::string value;
        if (equals != std::string::npos) {
            value = argument.substr(equals + 1);
        } else if (i + 1 < args.size() && (table.dashedValues || !args[i + 1].starts_with("--"))) {
            value = args[++i];
        } else {
            throw UsageError(table.missingValue ? table.missingValue(flag)
                                                : flagInMessage(table.command, flag) + ": expected a value");
        }
        while (row->takesList && i + 1 < args.size() && !isOption(table, args[i + 1])) value += " " + args[++i];
        row->apply(flag, value);
    }
    if (help) return given;
    for (const OptionConflict& conflict : table.conflicts) {
        if (given.contains(conflict.first) && given.contains(conflict.second))
            throw UsageError(conflict.message);
    }
    return given;
}

}  // namespace rotlab::app
