#include "options.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace scope {

namespace {

double parse_seconds(const std::string &v) {
    errno = 0;
    char *end = nullptr;
    double d = std::strtod(v.c_str(), &end);
    if (v.empty() || *end || errno || !(d > 0) || d > 3600)
        throw UsageError("--seconds wants a number of seconds > 0 and at most 3600, not '" + v + "'");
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

std::vector<std::string> parse_signals(const std::string &v) {
    std::vector<std::string> out;
    std::size_t start = 0;
    for (;;) {
        std::size_t comma = v.find(',', start);
        std::string item = v.substr(start, comma - start);
        const auto &analog = analog_signal_names();
        if (!is_pin_name(item) && std::find(analog.begin(), analog.end(), item) == analog.end())
            throw UsageError("unknown signal '" + item + "' in --trace (" + known_signals() + ")");
        if (std::find(out.begin(), out.end(), item) != out.end())
            throw UsageError("signal '" + item + "' is named twice in --trace");
        out.push_back(item);
        if (comma == std::string::npos)
            return out;
        start = comma + 1;
    }
}

std::string parse_board(const std::string &v) {
    const auto &boards = board_names();
    if (std::find(boards.begin(), boards.end(), v) == boards.end())
        throw UsageError("unknown board '" + v + "' (boards: slave, slave-silent)");
    return v;
}

} // namespace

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
    static const std::vector<std::string> names{"slave", "slave-silent"};
    return names;
}

ScopeOptions parse_options(const std::vector<std::string> &args) {
    ScopeOptions o;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string &a = args[i];
        auto value = [&]() -> const std::string & {
            if (i + 1 >= args.size())
                throw UsageError(a + " needs a value (see --help)");
            return args[++i];
        };
        if (a == "--help" || a == "-h")
            o.help = true;
        else if (a == "--board")
            o.board = parse_board(value());
        else if (a == "--seconds")
            o.seconds = parse_seconds(value());
        else if (a == "--vcd")
            o.vcd_path = value();
        else if (a == "--png")
            o.png_path = value();
        else if (a == "--trace")
            o.signals = parse_signals(value());
        else if (a == "--firmware")
            o.firmware = value();
        else if (a == "--scu")
            o.scu = parse_scu(value());
        else if (a == "--no-spin-ff")
            o.spin_fast_forward = false;
        else
            throw UsageError("unknown option '" + a + "' (see --help)");
    }
    return o;
}

const char *usage_text() {
    return R"(usage: scope [--board NAME] [--seconds S] [--vcd FILE] [--png FILE] [--trace SIGNALS]
             [--firmware FILE] [--scu N] [--no-spin-ff]

Runs a board for S seconds of simulated time, records the signals, prints the
period and pulse width of each PWM channel (RC0..RC2: servos 0..2), and writes
the recording as a VCD and a PNG on request.

  --board NAME      slave (default): one slave board - the MCU, its 74HC4051,
                    three servos (HS-645MG hip and knee of a leg, HS-311) and
                    four foot sensors - with a master stand-in on CAN sending
                    actuation packet 0 every 20 ms: home positions until the
                    slave reports calibration, then a move to 30, -45, 20 deg
                    over 25 ticks (0.5 s).
                    slave-silent: the same board, the master sending nothing.
  --seconds S       simulated time, > 0 and at most 3600 (default 4: the
                    slave firmware calibrates, then the move starts)
  --vcd FILE        write the signals as a VCD, time unit 1 Tcy: pins as
                    1-bit wires, analog signals as real variables (volts)
  --png FILE        draw the signals as a PNG: pins as 0/1 lanes, analog
                    signals as lines scaled to their range, a time axis
  --trace SIGNALS   comma-separated signals to record (default
                    RC0,RC1,RC2,RB0,AN0,servo0,servo1,servo2):
                      RA0-RA5, RB0-RB7, RC0-RC7   the MCU's pins
                      AN0                         the multiplexer's output Z at
                                                  the AN0 pin (source side)
                      servo0, servo1, servo2      the servos' output lines
                                                  (pot plus current bumps), Y0-Y2
                      FL, FR, RL, RR              the foot force sensors, Y3-Y6
                    analog signals are sampled every 10 us and at each change
  --firmware FILE   the slave firmware (default: build/firmware/slave.so of
                    the build tree this scope was built in)
  --scu N           the SCU id on the board's jumpers RA1..RA3, 0..7 (default 0)
  --no-spin-ff      run spin loops iteration by iteration (same results, slower)
  --help            this text

The table has one row each for period (rising to rising edge) and pulse width
(rising to falling edge) of each channel: count, min, mean, max and jitter
(max - min), in us and in Tcy.

Exit status: 0 after a run; 1 for an unusable firmware file or a firmware
fault; 2 for a usage error (unknown option, bad number, unknown board or
signal, a file that cannot be written).  Errors are one line on stderr.
)";
}

} // namespace scope
