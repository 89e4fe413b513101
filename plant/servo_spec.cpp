#include "plant/servo_spec.h"

#include "plant/toml_file.h"

#include <cmath>
#include <fstream>
#include <iterator>
#include <optional>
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

// One [servo] section; every value a number, integers welcome.
ServoSpec read_section(const std::string &origin, const std::string &name, const toml::table &section) {
    ServoSpec spec;
    for (auto &&[key, node] : section) {
        auto field = kFields.find(std::string(key.str()));
        if (field == kFields.end())
            toml_fail(origin, key.source(), "unknown key '" + std::string(key.str()) + "' in [" + name + "]");
        std::optional<double> v = node.is_number() ? node.value<double>() : std::nullopt;
        if (!v || !std::isfinite(*v))
            toml_fail(origin, node.source(), std::string(key.str()) + " wants a finite number");
        spec.*(field->second) = *v;
    }
    return spec;
}

} // namespace

std::map<std::string, ServoSpec> read_servo_presets(std::istream &in, const std::string &origin) {
    std::string text(std::istreambuf_iterator<char>(in), {});
    toml::table doc = toml_parse(text, origin);
    std::map<std::string, ServoSpec> presets;
    for (auto &&[key, node] : doc) {
        const toml::table *section = node.as_table();
        if (!section)
            toml_fail(origin, key.source(), "key '" + std::string(key.str()) + "' outside a [servo] section");
        presets[std::string(key.str())] = read_section(origin, std::string(key.str()), *section);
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
