#include "plant/servo_spec.h"

#include <fstream>
#include <stdexcept>

namespace pic18 {

namespace {

using Field = double ServoSpec::*;

const std::map<std::string, Field> kFields = {
    {"sec_per_60deg", &ServoSpec::sec_per_60deg},
    {"stall_kgcm", &ServoSpec::stall_kgcm},
    {"dead_band_us", &ServoSpec::dead_band_us},
    {"loop_tau_s", &ServoSpec::loop_tau_s},
    {"motor_tau_s", &ServoSpec::motor_tau_s},
    {"stall_amps", &ServoSpec::stall_amps},
    {"centre_us", &ServoSpec::centre_us},
    {"us_per_end", &ServoSpec::us_per_end},
    {"travel_deg", &ServoSpec::travel_deg},
    {"valid_min_us", &ServoSpec::valid_min_us},
    {"valid_max_us", &ServoSpec::valid_max_us},
    {"frame_s", &ServoSpec::frame_s},
    {"pot_volts_centre", &ServoSpec::pot_volts_centre},
    {"pot_volts_per_end", &ServoSpec::pot_volts_per_end},
    {"pot_ohms", &ServoSpec::pot_ohms},
    {"sense_volts_per_amp", &ServoSpec::sense_volts_per_amp},
};

std::string trim(const std::string &s) {
    auto b = s.find_first_not_of(" \t\r");
    if (b == std::string::npos)
        return "";
    return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

double number(const std::string &text) {
    std::size_t used = 0;
    double v = std::stod(text, &used); // throws on no digits
    if (used != text.size())
        throw std::invalid_argument(text);
    return v;
}

} // namespace

std::map<std::string, ServoSpec> read_servo_presets(std::istream &in, const std::string &origin) {
    std::map<std::string, ServoSpec> presets;
    ServoSpec *current = nullptr;
    std::string raw;
    for (int n = 1; std::getline(in, raw); ++n) {
        auto fail = [&](const std::string &what) {
            throw std::runtime_error(origin + ":" + std::to_string(n) + ": " + what);
        };
        std::string line = trim(raw.substr(0, raw.find('#')));
        if (line.empty())
            continue;
        if (line.front() == '[') {
            if (line.back() != ']' || line.size() < 3)
                fail("bad section header '" + line + "'");
            current = &presets[trim(line.substr(1, line.size() - 2))];
            continue;
        }
        auto eq = line.find('=');
        if (eq == std::string::npos)
            fail("expected 'key = value', got '" + line + "'");
        if (!current)
            fail("key outside a [servo] section");
        std::string key = trim(line.substr(0, eq)), value = trim(line.substr(eq + 1));
        auto field = kFields.find(key);
        if (field == kFields.end())
            fail("unknown key '" + key + "'");
        try {
            current->*(field->second) = number(value);
        } catch (const std::logic_error &) {
            fail("bad number '" + value + "' for " + key);
        }
    }
    return presets;
}

std::map<std::string, ServoSpec> load_servo_presets(const std::string &path) {
    std::ifstream in(path);
    if (!in)
        throw std::runtime_error(path + ": cannot open");
    return read_servo_presets(in, path);
}

} // namespace pic18
