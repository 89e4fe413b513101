#include "pic18sim/cli.h"

#include <CLI/CLI.hpp>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <ranges>
#include <sstream>

namespace pic18::cli {

namespace {

class HelpLayout : public CLI::Formatter {
public:
    HelpLayout(std::string usage, std::size_t column) : usage_(std::move(usage)) { column_width(column); }

    // CLI11's default puts the description first and lists positionals;
    // the apps' usage lines name their positionals, so they come first.
    std::string make_help(const CLI::App *app, std::string, CLI::AppFormatMode mode) const override {
        std::ostringstream out;
        out << usage_ << "\n" << app->get_description() << "\n" << make_groups(app, mode) << "\n" << make_footer(app);
        return out.str();
    }

    // "-h, --help"; CLI11's own would show a flag's default ("--usart-pty{}").
    std::string make_option_name(const CLI::Option *opt, bool) const override {
        std::string names;
        for (const std::string &s : opt->get_snames())
            names += "-" + s + ", ";
        for (const std::string &l : opt->get_lnames())
            names += "--" + l + ", ";
        return names.substr(0, names.size() - 2);
    }

private:
    std::string usage_;
};

} // namespace

void configure(CLI::App &app, const std::string &usage, std::size_t column) {
    app.formatter(std::make_shared<HelpLayout>(usage, column));
    app.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
    app.set_help_flag();
    app.allow_extras();
}

void add_help_flag(CLI::App &app, bool &help) { app.add_flag("-h,--help", help, "this text"); }

CLI::Option *add_value(CLI::App &app, const std::string &name, const std::string &text,
                       std::function<void(const std::string &)> take, const std::string &description) {
    return app.add_option_function<std::string>(name, std::move(take), description)
        ->option_text(text)
        ->trigger_on_parse();
}

void add_threads_option(CLI::App &app, unsigned &threads) {
    add_value(
        app, "--threads", "N",
        [&threads](const std::string &v) {
            std::optional<double> n = number(v);
            if (!n || *n < 1 || *n > 64 || *n != static_cast<unsigned>(*n))
                throw UsageError("--threads wants a whole number from 1 to 64, not '" + v + "'");
            threads = static_cast<unsigned>(*n);
        },
        "host threads for the MCUs, 1 to 64 (default: this machine's\ncores); the results are the same for any number");
}

double parse_pace(const std::string &v) {
    std::optional<double> d = number(v);
    if (!d || !(*d >= 0) || !std::isfinite(*d))
        throw UsageError("--pace wants a number >= 0 (1 = real time, 0 = as fast as possible), not '" + v + "'");
    return *d;
}

void parse(CLI::App &app, const std::vector<std::string> &args) {
    std::vector<std::string> reversed(args.rbegin(), args.rend()); // CLI11 takes them from the back
    try {
        app.parse(reversed);
    } catch (const CLI::ArgumentMismatch &e) {
        // An option takes the next argument as its value whatever it is,
        // so only the last argument can lack one.
        const CLI::Option *last = app.get_option_no_throw(args.back());
        if (last && last->get_type_size() != 0)
            throw UsageError(args.back() + " needs a value (see --help)");
        throw UsageError(e.what());
    } catch (const CLI::ParseError &e) {
        throw UsageError(e.what());
    }
    if (!app.remaining().empty())
        throw UsageError("unknown option '" + app.remaining().front() + "' (see --help)");
}

std::optional<double> number(const std::string &text) {
    errno = 0;
    char *end = nullptr;
    double d = std::strtod(text.c_str(), &end);
    if (text.empty() || *end || errno)
        return std::nullopt;
    return d;
}

std::vector<std::string> split_commas(const std::string &text) {
    std::vector<std::string> out;
    for (auto item : std::views::split(text, ','))
        out.emplace_back(item.begin(), item.end());
    return out;
}

int guarded(const char *prog, const std::function<int()> &body) {
    try {
        return body();
    } catch (const UsageError &e) {
        std::cerr << prog << ": " << e.what() << std::endl;
        return 2;
    } catch (const std::exception &e) {
        std::cerr << prog << ": " << e.what() << std::endl;
        return 1;
    }
}

} // namespace pic18::cli
