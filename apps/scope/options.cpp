#include "scope/options.h"

#include "telemetry/url.h"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace scope {

namespace {

// NaN unless the whole text is a number.
double parse_number(const std::string &v) { return pic18::cli::number(v).value_or(std::nan("")); }

double parse_seconds(const std::string &v) {
    double d = parse_number(v);
    if (!(d > 0) || d > 3600)
        throw UsageError("--seconds wants a number of seconds > 0 and at most 3600, not '" + v + "'");
    return d;
}

double parse_instant(const std::string &option, const std::string &v) {
    double d = parse_number(v);
    if (!(d >= 0) || d > 3600)
        throw UsageError(option + " wants a number of seconds >= 0 and at most 3600, not '" + v + "'");
    return d;
}

int parse_scu(const std::string &v) {
    if (v.size() != 1 || v[0] < '0' || v[0] > '7')
        throw UsageError("--scu wants an SCU id 0..7, not '" + v + "'");
    return v[0] - '0';
}

std::string known_signals() {
    std::string s = "pins RA0-RA5, RB0-RB7, RC0-RC7; analog";
    for (const std::string &a : analog_signal_names())
        s += " " + a;
    return s;
}

bool is_signal_name(const std::string &name) {
    const auto &analog = analog_signal_names();
    return is_pin_name(name) || std::find(analog.begin(), analog.end(), name) != analog.end();
}

void check_signals(const ScopeOptions &o) {
    std::vector<std::string> seen;
    for (const std::string &s : o.signals) {
        split_signal(o.board, s);
        if (std::find(seen.begin(), seen.end(), s) != seen.end())
            throw UsageError("signal '" + s + "' is named twice in --trace");
        seen.push_back(s);
    }
}

std::vector<std::string> default_signals(const std::string &board) {
    if (board_units(board) == 1)
        return {"RC0", "RC1", "RC2", "RB0", "AN0", "servo0", "servo1", "servo2"};
    std::vector<std::string> out{"u0.RC0", "u0.RC1", "u0.RC2"};
    for (int u = 1; u < board_units(board); ++u)
        out.push_back("u" + std::to_string(u) + ".RC0");
    for (const char *s : {"u0.servo0", "u0.servo1"})
        out.emplace_back(s);
    return out;
}

std::string parse_board(const std::string &v) {
    const auto &boards = board_names();
    if (std::find(boards.begin(), boards.end(), v) == boards.end())
        throw UsageError("unknown board '" + v + "' (boards: slave, slave-silent, robot)");
    return v;
}

// Checks that need every option: the window against the run, --scu and
// the signals against the board.
void finish(ScopeOptions &o, bool scu_given) {
    if (scu_given && board_units(o.board) > 1)
        throw UsageError("--scu is for the one-unit boards; board " + o.board + " has SCU ids 0.." +
                         std::to_string(board_units(o.board) - 1));
    if (o.to < 0)
        o.to = o.seconds;
    if (o.to > o.seconds)
        throw UsageError("--to " + format_seconds(o.to) + " is past the run's end (--seconds " +
                         format_seconds(o.seconds) + ")");
    if (!(o.from < o.to))
        throw UsageError("--from " + format_seconds(o.from) + " is not before --to " + format_seconds(o.to));
    if (o.signals.empty())
        o.signals = default_signals(o.board);
    check_signals(o);
}

} // namespace

std::string format_seconds(double s) { return fmt::format("{:g}", s); }

const std::vector<std::string> &analog_signal_names() {
    static const std::vector<std::string> names{"AN0", "servo0", "servo1", "servo2", "FL", "FR", "RL", "RR"};
    return names;
}

bool is_pin_name(const std::string &n) {
    if (n.size() != 3 || n[0] != 'R')
        return false;
    char top = n[1] == 'A' ? '5' : (n[1] == 'B' || n[1] == 'C') ? '7' : 0;
    return top && n[2] >= '0' && n[2] <= top;
}

const std::vector<std::string> &board_names() {
    static const std::vector<std::string> names{"slave", "slave-silent", "robot"};
    return names;
}

int board_units(const std::string &board) { return board == "robot" ? 8 : 1; }

// "uN." names unit N on a multi-unit board; one-unit boards take plain names.
SignalName split_signal(const std::string &board, const std::string &signal) {
    int units = board_units(board);
    bool prefixed = signal.size() > 3 && signal[0] == 'u' && signal[1] >= '0' && signal[1] <= '9' && signal[2] == '.';
    std::string name = prefixed ? signal.substr(3) : signal;
    if (!is_signal_name(name))
        throw UsageError("unknown signal '" + signal + "' in --trace (" + known_signals() +
                         (units > 1 ? "; each after a unit prefix u0. .. u" + std::to_string(units - 1) + ".)" : ")"));
    if (units == 1 && prefixed)
        throw UsageError("signal '" + signal + "': board " + board + " has one unit, name its signals plainly ('" +
                         name + "')");
    if (units > 1 && !prefixed)
        throw UsageError("signal '" + signal + "' needs a unit prefix on board " + board + " (u0." + name + " .. u" +
                         std::to_string(units - 1) + "." + name + ")");
    int unit = prefixed ? signal[1] - '0' : 0;
    if (unit >= units)
        throw UsageError("signal '" + signal + "': board " + board + " has units u0..u" + std::to_string(units - 1));
    return {unit, name};
}

namespace {

constexpr const char *kUsage = R"(usage: scope [--board NAME] [--seconds S] [--from S] [--to S] [--vcd FILE]
             [--png FILE] [--trace SIGNALS] [--firmware FILE] [--scu N]
             [--no-spin-ff] [--threads N] [--pace FACTOR] [--lcm URL]
)";

constexpr const char *kDescription = R"(Runs a board for S seconds of simulated time, records the signals, prints the
period and pulse width of each PWM channel (RC0..RC2: servos 0..2), and writes
the recording as a VCD and a PNG on request.)";

constexpr const char *kBoard = R"(slave (default): one slave board - the MCU, its 74HC4051,
three servos (HS-645MG hip and knee of a leg, HS-311) and
four foot sensors - with a master stand-in on CAN sending
actuation packet 0 every 20 ms: home positions until the
slave reports calibration, then a move to 30, -45, 20 deg
over 25 ticks (0.5 s).
slave-silent: the same board, the master sending nothing.
robot: eight slave boards, SCU ids 0..7, on one CAN bus;
the master polls every unit each 20 ms, home until it
reports calibration, then unit N moves to 30-8N, -45+6N,
20-6N deg over 25+5N ticks.)";

constexpr const char *kTrace = R"(comma-separated signals to record (default
RC0,RC1,RC2,RB0,AN0,servo0,servo1,servo2; on robot
u0.RC0,u0.RC1,u0.RC2,u1.RC0,...,u7.RC0,u0.servo0,u0.servo1):
  RA0-RA5, RB0-RB7, RC0-RC7   the MCU's pins
  AN0                         the multiplexer's output Z at
                              the AN0 pin (source side)
  servo0, servo1, servo2      the servos' output lines
                              (pot plus current bumps), Y0-Y2
  FL, FR, RL, RR              the foot force sensors, Y3-Y6
on robot each name takes its unit's prefix u0. .. u7.
(u3.RC0, u3.servo1); the one-unit boards take plain names.
analog signals are sampled every 10 us and at each change)";

constexpr const char *kFooter = R"(The table has one row each for period (rising to rising edge) and pulse width
(rising to falling edge) of each channel of each unit: count, min, mean, max
and jitter (max - min), in us and in Tcy.  Then the master's traffic, each
unit's last sensor packet 0, the CAN bus's frames and load, and each MCU's
summary.

Exit status: 0 after a run; 1 for an unusable firmware file, a firmware
fault or an output file that cannot be written to the end; 2 for a usage
error (unknown option, bad number, unknown board or signal, a window outside
the run, a file that cannot be opened).  Errors are one line on stderr.)";

// The options in the order --help lists them; each callback checks its
// value as it comes, finish() what needs several.
void build(CLI::App &app, ScopeOptions &o) {
    pic18::cli::configure(app, kUsage, 20);
    app.description(kDescription);
    app.footer(kFooter);
    pic18::cli::add_value(
        app, "--board", "NAME", [&o](const std::string &v) { o.board = parse_board(v); }, kBoard);
    pic18::cli::add_value(
        app, "--seconds", "S", [&o](const std::string &v) { o.seconds = parse_seconds(v); },
        "simulated time, > 0 and at most 3600 (default 4: the\nslave firmware calibrates, then the move starts)");
    pic18::cli::add_value(
        app, "--from", "S", [&o](const std::string &v) { o.from = parse_instant("--from", v); },
        "the window of simulated time the VCD and the PNG show,\n0 <= from < to <= --seconds (default the whole "
        "run); the\ntable and the summaries cover the whole run");
    pic18::cli::add_value(
        app, "--to", "S", [&o](const std::string &v) { o.to = parse_instant("--to", v); },
        "the window's end (see --from)");
    app.add_option("--vcd", o.vcd_path,
                   "write the signals as a VCD, time unit 1 Tcy: pins as\n1-bit wires, analog signals as real "
                   "variables (volts)")
        ->option_text("FILE");
    app.add_option("--png", o.png_path,
                   "draw the signals as a PNG: pins as 0/1 lanes, analog\nsignals as lines scaled to their range, a "
                   "time axis")
        ->option_text("FILE");
    pic18::cli::add_value(
        app, "--trace", "SIGNALS", [&o](const std::string &v) { o.signals = pic18::cli::split_commas(v); }, kTrace);
    app.add_option("--firmware", o.firmware,
                   "the slave firmware, every unit's (default:\nbuild/firmware/slave.so of the build tree this scope "
                   "was\nbuilt in)")
        ->option_text("FILE");
    pic18::cli::add_value(
        app, "--scu", "N", [&o](const std::string &v) { o.scu = parse_scu(v); },
        "the SCU id on the board's jumpers RA1..RA3, 0..7 (default\n0); one-unit boards only");
    app.add_flag_callback(
        "--no-spin-ff", [&o] { o.spin_fast_forward = false; },
        "run spin loops iteration by iteration (same results, slower)");
    pic18::cli::add_threads_option(app, o.threads);
    pic18::cli::add_value(
        app, "--pace", "FACTOR", [&o](const std::string &v) { o.pace = pic18::cli::parse_pace(v); },
        "at most FACTOR simulated seconds per wall second, held at\nevery 20 ms (1: real time; default 0: as fast "
        "as\npossible), for --lcm listeners that must keep up");
    telemetry::add_lcm_option(app, o.lcm_url, "publish the units' and the bus's figures every 20 ms");
    pic18::cli::add_help_flag(app, o.help);
}

} // namespace

ScopeOptions parse_options(const std::vector<std::string> &args) {
    ScopeOptions o;
    CLI::App app;
    build(app, o);
    pic18::cli::parse(app, args);
    if (!o.help)
        finish(o, app.count("--scu") > 0);
    return o;
}

const char *usage_text() {
    static const std::string text = [] {
        ScopeOptions o;
        CLI::App app;
        build(app, o);
        return app.help();
    }();
    return text.c_str();
}

} // namespace scope
