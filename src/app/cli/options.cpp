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

}  // namespace

GivenOptions parseOptions(const OptionTable& table, const std::vector<std::string>& args) {
    GivenOptions given(table.command);
    bool help = false;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& flag = args[i];
        const OptionRow* row = findRow(table, flag);
        if (row == nullptr) throw UsageError(table.unknownOption(flag));
        given.add(row->flag, flag);
        help = help || row->help;
        if (!row->takesValue) {
            row->apply(flag, "");
            continue;
        }
        if (i + 1 >= args.size()) throw UsageError(flagInMessage(table.command, flag) + ": expected a value");
        row->apply(flag, args[++i]);
    }
    if (help) return given;
    for (const OptionConflict& conflict : table.conflicts) {
        if (given.contains(conflict.first) && given.contains(conflict.second))
            throw UsageError(conflict.message);
    }
    return given;
}

}  // namespace rotlab::app
