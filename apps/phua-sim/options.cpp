#include "phua-sim/options.h"

#include "can/faults.h"
#include "telemetry/url.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>

namespace phua {

namespace {

namespace cli = pic18::cli;

constexpr const char *kUsage = "usage: phua-sim [options]";

constexpr const char *kDescription = R"(The PHUA robot's electronics on one command: the master MCU (firmware/master)
with its USART on a pseudo-terminal for the PC, and the eight slave control
units (firmware/slave, SCU ids 0..7, each with its three servos, leg and foot
sensors) on one CAN bus at 1 Mbit/s.  The pty's path is printed on stderr at
the start; the run lasts until SIGINT/SIGTERM or --seconds, then the summary.)";

constexpr const char *kFooter = R"(The summary: per unit its PWM periods and widths, the state of its last sensor
packet 0 on the bus (calibrated, deadlineError) and its CAN state; the
master's serial and CAN counters; every MCU's lost interrupts and ISR worst
cases.  Wall-clock figures are the only ones that vary between runs.

Exit status: 0 after a run (signalled or not); 1 for an unusable firmware
file, a firmware fault (outputs written up to it) or an output that cannot be
written; 2 for a usage error.  Errors are one line on stderr.)";

constexpr const char *kTrace = R"(comma-separated pins to write to the VCD, each with
its MCU's prefix: master.RC6, scu3.RC0 (MCUs master,
scu0..scu7; pins RA0-RA5, RB0-RB7, RC0-RC7); needs --vcd)";

double parse_seconds(const std::string &v) {
    std::optional<double> d = cli::number(v);
    if (!d || !(*d > 0) || *d > 86400)
        throw UsageError("--seconds wants simulated seconds > 0 and at most 86400, not '" + v + "'");
    return *d;
}

bool is_pin(const std::string &p) {
    static const std::string ports = "ABC";
    if (p.size() != 3 || p[0] != 'R' || ports.find(p[1]) == std::string::npos || p[2] < '0' || p[2] > '7')
        return false;
    return !(p[1] == 'A' && p[2] > '5');
}

bool is_mcu(const std::string &m) {
    return m == "master" || (m.size() == 4 && m.starts_with("scu") && m[3] >= '0' && m[3] <= '7');
}

TracedPin parse_pin(const std::string &item) {
    auto dot = item.find('.');
    TracedPin t{dot == std::string::npos ? "" : item.substr(0, dot),
                dot == std::string::npos ? item : item.substr(dot + 1)};
    if (!is_mcu(t.mcu) || !is_pin(t.pin))
        throw UsageError("--trace: '" + item +
                         "' is not MCU.PIN with MCU master or scu0..scu7 and PIN RA0-RA5, "
                         "RB0-RB7 or RC0-RC7 (like scu3.RC0)");
    return t;
}

std::vector<TracedPin> parse_trace(const std::string &v) {
    std::vector<TracedPin> out;
    for (const std::string &item : cli::split_commas(v)) {
        TracedPin t = parse_pin(item);
        if (std::any_of(out.begin(), out.end(), [&](const TracedPin &o) { return o.mcu == t.mcu && o.pin == t.pin; }))
            throw UsageError("--trace names " + item + " twice");
        out.push_back(t);
    }
    return out;
}

void check_fault(const std::string &spec) {
    try {
        can::parse_fault(spec);
    } catch (const can::FaultSpecError &e) {
        throw UsageError(std::string("--can-fault: ") + e.what());
    }
}

void check(const PhuaOptions &o) {
    if (!o.vcd_path.empty() && o.trace.empty())
        throw UsageError("--vcd FILE needs --trace PINS (like --trace master.RC6,scu0.RC0)");
    if (o.vcd_path.empty() && !o.trace.empty())
        throw UsageError("--trace PINS needs --vcd FILE");
}

// Host tools on the bus: each a node after the master (0) and the units (1..8).
void add_can_ports(CLI::App &app, PhuaOptions &o) {
    app.add_option(
           "--can-slcan", o.can_slcan_link,
           "put the bus on a new pseudo-terminal as an slcan\n(Lawicel) adapter for python-can, slcand; print its\n"
           "name on stderr; with PATH also a symlink there")
        ->expected(0, 1)
        ->option_text("[PATH]");
    app.add_option(
           "--can-socket", o.can_socket,
           "bridge the bus to a Linux CAN interface (vcan0, can0)\nthrough a CAN_RAW socket (docs/can-tools.md)")
        ->option_text("IFACE");
}

void build(CLI::App &app, PhuaOptions &o) {
    cli::configure(app, kUsage, 22);
    app.description(kDescription);
    app.footer(kFooter);
    cli::add_value(
        app, "--seconds", "S", [&o](const std::string &v) { o.seconds = parse_seconds(v); },
        "simulated time to run, > 0 (default: until SIGINT or\nSIGTERM)");
    cli::add_value(
        app, "--pace", "FACTOR", [&o](const std::string &v) { o.pace = cli::parse_pace(v); },
        "simulated seconds per wall second (default 1: real\ntime); 0 runs as fast as possible");
    app.add_option("--pty", o.pty_link, "also make a symlink PATH to the USART's pseudo-terminal")->option_text("PATH");
    app.add_option("--vcd", o.vcd_path, "write the --trace pins as a VCD, time unit 1 Tcy")->option_text("FILE");
    cli::add_value(
        app, "--trace", "PINS", [&o](const std::string &v) { o.trace = parse_trace(v); }, kTrace);
    app.add_option("--can-log", o.can_log, "write every frame on the bus as a candump log")->option_text("FILE");
    cli::add_value(
        app, "--can-fault", "SPEC",
        [&o](const std::string &v) {
            check_fault(v);
            o.can_faults.push_back(v);
        },
        "a fault on the CAN bus, as pic18sim's --can-fault\n(docs/runner.md); repeatable");
    telemetry::add_lcm_option(app, o.lcm_url, "publish telemetry");
    add_can_ports(app, o);
    app.add_flag("--json", o.json, "print the summary as one JSON object (keys:\ndocs/phua-sim.md)");
    app.add_option("--master-firmware", o.master_firmware,
                   "the master firmware (default: firmware/master.so of\nthe build tree phua-sim was built in)")
        ->option_text("FILE");
    app.add_option("--slave-firmware", o.slave_firmware,
                   "the slave firmware, every unit's (default:\nfirmware/slave.so of that build tree)")
        ->option_text("FILE");
    app.add_flag_callback(
        "--no-spin-ff", [&o] { o.spin_fast_forward = false; },
        "run spin loops iteration by iteration (same results,\nslower)");
    cli::add_threads_option(app, o.threads);
    cli::add_help_flag(app, o.help);
}

} // namespace

PhuaOptions parse_options(const std::vector<std::string> &args) {
    PhuaOptions o;
    o.master_firmware = PHUA_MASTER_FIRMWARE;
    o.slave_firmware = PHUA_SLAVE_FIRMWARE;
    CLI::App app;
    build(app, o);
    cli::parse(app, args);
    o.can_slcan = app.count("--can-slcan") > 0;
    if (!o.help)
        check(o);
    return o;
}

const char *usage_text() {
    static const std::string text = [] {
        PhuaOptions o;
        CLI::App app;
        build(app, o);
        return app.help();
    }();
    return text.c_str();
}

} // namespace phua
