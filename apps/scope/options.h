// Command line of the scope.
#pragma once

#include "mcu/system.h"

#include "pic18sim/cli.h"

#include <string>
#include <vector>

namespace scope {

using pic18::UsageError;

struct ScopeOptions {
    std::string board = "slave";
    double seconds = 4.0; // the slave calibrates in about 2.6 s, then moves
    // The window the VCD and the PNG show, in seconds; to < 0: the run's end.
    double from = 0.0, to = -1.0;
    std::string vcd_path, png_path;
    // Names as given: "RC0" on a one-unit board, "u3.RC0" on a multi-unit one.
    std::vector<std::string> signals;
    std::string firmware; // empty: the slave firmware of this build tree
    int scu = 0;
    std::string lcm_url; // --lcm: telemetry and commands (docs/telemetry.md), or empty
    bool spin_fast_forward = true;
    unsigned threads = pic18::System::default_threads(); // --threads N
    double pace = 0; // --pace: simulated seconds per wall second at most; 0: as fast as possible
    bool help = false;
};

// The analog signals by name: AN0, servo0..servo2, FL, FR, RL, RR.
const std::vector<std::string> &analog_signal_names();
bool is_pin_name(const std::string &name);
const std::vector<std::string> &board_names();
// How many slave units a board has (robot 8, the others 1).
int board_units(const std::string &board);

// A traced signal: the unit it belongs to and its name on that unit.
struct SignalName {
    int unit;
    std::string name;
};
// Splits "u3.RC0" into unit 3 and "RC0"; a plain name is unit 0's.  Throws
// UsageError for a name the board does not have.
SignalName split_signal(const std::string &board, const std::string &signal);

// "%g" of a number of seconds, for messages and titles.
std::string format_seconds(double s);

// Throws UsageError with a one-line reason.
ScopeOptions parse_options(const std::vector<std::string> &args);
const char *usage_text();

} // namespace scope
