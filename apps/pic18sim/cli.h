// What every app's command line shares, on CLI11: the usage error, the
// layout of --help, and CLI11's parse errors turned into one-line reasons.
#pragma once

#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace CLI {
class App;
class Option;
} // namespace CLI

namespace pic18 {

// A bad command line: main() prints it as one line and exits with 2.
class UsageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

namespace cli {

// --help as the apps write it: the usage lines, the app's description,
// the options with their descriptions from column `column` on (each
// option's value named by its option_text: "--cycles N"), the footer.
// Every option's last value wins, as on most command lines.
void configure(CLI::App &app, const std::string &usage, std::size_t column);
// -h, --help: sets `help` (the app prints app.help() itself); listed last.
void add_help_flag(CLI::App &app, bool &help);

// An option with one value, shown as "NAME TEXT" in --help, which `take`
// checks and stores as it comes, in command-line order: every occurrence
// is checked, the last one wins.
CLI::Option *add_value(CLI::App &app, const std::string &name, const std::string &text,
                       std::function<void(const std::string &)> take, const std::string &description);

// --threads N: the host threads the MCUs run on (System::set_threads),
// a whole number from 1 to 64; `threads` holds the default until given.
void add_threads_option(CLI::App &app, unsigned &threads);
// --pace FACTOR: simulated seconds per wall second, 0 as fast as possible.
double parse_pace(const std::string &v);

// Parses `args` (without the program name) into `app`; throws UsageError
// naming the option for an unknown option or a missing value, or with
// CLI11's reason.  The options' callbacks check their values and throw
// UsageError themselves, which passes through.
void parse(CLI::App &app, const std::vector<std::string> &args);

// main()'s frame in every app: `body`'s result, or its error as one line
// "PROG: reason" on stderr, exit 2 for a UsageError and 1 for any other.
int guarded(const char *prog, const std::function<int()> &body);

// The whole text as a number (strtod's syntax: 1e9, 0x10, inf), or nothing.
std::optional<double> number(const std::string &text);

// The items of a comma-separated list, empty ones included.
std::vector<std::string> split_commas(const std::string &text);

} // namespace cli
} // namespace pic18
