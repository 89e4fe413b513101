// The figures of one RC servo model, and the presets file that holds them
// (plant/servos.conf, TOML read by toml++: a table per servo model, its
// keys ServoSpec's fields, every value a number).
#pragma once

#include <istream>
#include <map>
#include <string>

namespace pic18 {

struct ServoSpec {
    double sec_per_60deg = 0.19; // no-load speed at 4.8 V
    double stall_kgcm = 3.0;     // stall torque at 4.8 V
    double dead_band_us = 5;     // pulse-width dead band, whole width
    double loop_tau_s = 0.075;   // small-signal closed-loop time constant
    double motor_tau_s = 0.010;  // mechanical time constant at the output (chosen)
    double stall_amps = 0.5;     // drive current at stall
    double centre_us = 1500;     // pulse width at 0 degrees
    double us_per_end = 500;     // width change from the centre to an end
    double travel_deg = 90;      // angle at an end, either side
    double valid_min_us = 500;   // shorter or longer pulses are ignored
    double valid_max_us = 2500;
    double frame_s = 0.020; // PWM period the drive stretch is scaled to
    double pot_volts_centre = 1.5;
    double pot_volts_per_end = 0.5;
    double pot_ohms = 2500;
    double sense_volts_per_amp = 1.0; // current bump added to the pot line
};

// Reads presets; throws std::runtime_error("<origin>:<line>: <what>") on
// TOML that does not parse (quoting the line), an unknown key, a value that
// is not a finite number, or a key outside a servo's table.
std::map<std::string, ServoSpec> read_servo_presets(std::istream &in, const std::string &origin);
std::map<std::string, ServoSpec> load_servo_presets(const std::string &path);

} // namespace pic18
