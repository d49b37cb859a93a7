// The table-driven option parser of `rotlab capture` and the window: a command is a table
// of rows {flag, aliases, takes a value, handler} and the pairs of rows that exclude each
// other; one loop reads any table. The rules are the same for every command: an unknown
// flag, a flag without its value, a repeated option ("capture -o: given more than once") and
// a conflicting pair are refused with one line naming the flags (UsageError, exit 2).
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
    bool takesValue = false;                // the next argument is its value, whatever it is
    std::function<void(const std::string& flag, const std::string& value)> apply;
    bool help = false;  // given: the conflicts are not checked (the command prints its help)
};

// Two options that cannot be given together, and the whole message when they are.
struct OptionConflict {
    std::string_view first, second;  // rows' flags
    std::string_view message;
};

struct OptionTable {
    // "capture": messages read "capture --size: ..."; empty (the window): "--size: ...".
    std::string_view command;
    std::vector<OptionRow> rows;
    std::vector<OptionConflict> conflicts;
    // The message for an argument no row names.
    std::function<std::string(const std::string& flag)> unknownOption;
};

// "capture --size" (or "--size" for a table without a command): how messages name a flag.
std::string flagInMessage(std::string_view command, std::string_view flag);

// The one repeat rule: remembers which options were given and refuses one given again
// ("<command> <flag as spelled>: given more than once"). `calc` uses it for its flags too.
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

// Runs each argument's row in order (a row taking a value consumes the next argument), then
// refuses a declared conflicting pair (unless a help row was given). Returns the flags of
// the options given.
GivenOptions parseOptions(const OptionTable& table, const std::vector<std::string>& args);

}  // namespace rotlab::app
