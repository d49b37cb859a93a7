// The table-driven option parser of `rotlab calc`, `rotlab capture` and the window: a command
// is a table of rows {flag, aliases, takes a value, handler} and the pairs of rows that
// exclude each other; one loop reads any table. The rules are the same for every command: an
// unknown flag, a flag without its value, a repeated option ("capture -o: given more than
// once") and a conflicting pair are refused with one line naming the flags (UsageError,
// exit 2). A table may also take positional values, "--flag=value" and a help flag that wins
// wherever it stands (calc does).
#pragma once

#include <functional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace rotlab::app {

// One option. The handler gets the flag as spelled (for its messages) and its value ("" for
// a switch); it parses and checks the value and stores it, throwing UsageError when bad.
struct OptionRow {
    std::string_view flag;                  // "--output": the name conflicts refer to
    std::vector<std::string_view> aliases;  // other spellings of the same option: {"-o"}
    bool takesValue = false;                // the next argument is its value
    std::function<void(const std::string& flag, const std::string& value)> apply;
    bool help = false;  // given: the conflicts are not checked (the command prints its help)
    bool repeatable = false;  // may be given again (calc's --json): no "given more than once"
    // The value is the next argument and every one after it up to the next option, joined by
    // single spaces (calc's --points X0,Y0 X1,Y1 ...).
    bool takesList = false;
};

// Two options that cannot be given together, and the whole message when they are.
struct OptionConflict {
    std::string_view first, second;  // rows' flags
    std::string message;
};

struct OptionTable {
    // "capture": messages read "capture --size: ..."; empty (the window, calc): "--size: ...".
    std::string_view command;
    std::vector<OptionRow> rows;
    std::vector<OptionConflict> conflicts;
    // The message for an argument no row names (the flag before any "=value").
    std::function<std::string(const std::string& flag)> unknownOption;
    // Set: the table takes positional values, each handed here in order. An argument is then
    // an option only when it starts with "--" or is a row's spelling ("-1,0,0,0" is a value),
    // and "--" ends the options (every argument after it is a value). Unset: every argument
    // must be an option.
    std::function<void(const std::string& value)> positional;
    // "--flag=value" gives a value too ("--json=1": "--json: takes no value").
    bool valueAfterEquals = false;
    // A value may start with "--" ("-o --x.png" writes '--x.png'); false: an option followed
    // by one is missing its value.
    bool dashedValues = true;
    // The message for an option without its value; unset: "<command> <flag>: expected a value".
    std::function<std::string(const std::string& flag)> missingValue;
    // A help row's spelling anywhere on the line (even as a value, even after "--") applies
    // that row alone and ends the parse: help wins over every other argument.
    bool helpAnywhere = false;
};

// "capture --size" (or "--size" for a table without a command): how messages name a flag.
std::string flagInMessage(std::string_view command, std::string_view flag);

// The one repeat rule: remembers which options were given and refuses one given again
// ("<command> <flag as spelled>: given more than once").
class GivenOptions {
public:
    explicit GivenOptions(std::string_view command) : command_(command) {}
    // Notes option `canonical` (spelled `spelled` here); UsageError if it was given before.
    void add(std::string_view canonical, std::string_view spelled);
    bool contains(std::string_view canonical) const { return given_.contains(canonical); }

private:
    std::string_view command_;
    std::set<std::string, std::less<>> given_;
};

// Runs each argument's row in order (a row taking a value consumes its value), hands the
// other arguments to table.positional, then refuses a declared conflicting pair (unless a
// help row was given). Returns the flags of the options given.
GivenOptions parseOptions(const OptionTable& table, const std::vector<std::string>& args);

}  // namespace rotlab::app
