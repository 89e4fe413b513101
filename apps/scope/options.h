// Command line of the scope.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace scope {

class UsageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct ScopeOptions {
    std::string board = "slave";
    double seconds = 4.0; // the slave calibrates in about 2.6 s, then moves
    std::string vcd_path, png_path;
    std::vector<std::string> signals{"RC0", "RC1", "RC2", "RB0", "AN0", "servo0", "servo1", "servo2"};
    std::string firmware; // empty: the slave firmware of this build tree
    int scu = 0;
    bool spin_fast_forward = true;
    bool help = false;
};

// The analog signals by name: AN0, servo0..servo2, FL, FR, RL, RR.
const std::vector<std::string> &analog_signal_names();
bool is_pin_name(const std::string &name);
const std::vector<std::string> &board_names();

// Throws UsageError with a one-line reason.
ScopeOptions parse_options(const std::vector<std::string> &args);
const char *usage_text();

} // namespace scope
