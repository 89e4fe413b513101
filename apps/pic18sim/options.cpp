#include "pic18sim/options.h"

#include "can/faults.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace pic18 {

namespace {

uint64_t parse_count(const std::string &opt, const std::string &v) {
    errno = 0;
    char *end = nullptr;
    double d = std::strtod(v.c_str(), &end); // accepts 1e9 as well as 1000000000
    if (v.empty() || *end || errno || !(d >= 1) || d > 1.8e19 || d != std::floor(d))
        throw UsageError(opt + " wants a whole number of cycles >= 1, not '" + v + "'");
    return static_cast<uint64_t>(d);
}

double parse_positive(const std::string &opt, const std::string &v) {
    errno = 0;
    char *end = nullptr;
    double d = std::strtod(v.c_str(), &end);
    if (v.empty() || *end || errno || !(d > 0) || !std::isfinite(d))
        throw UsageError(opt + " wants a positive number, not '" + v + "'");
    return d;
}

double parse_pace(const std::string &v) {
    errno = 0;
    char *end = nullptr;
    double d = std::strtod(v.c_str(), &end);
    if (v.empty() || *end || errno || !(d >= 0) || !std::isfinite(d))
        throw UsageError("--pace wants a number >= 0 (1 = real time, 0 = as fast as possible), not '" + v + "'");
    return d;
}

// The bus counts whole nanoseconds per bit; CAN runs from 1 Mbit/s down to
// a few kbit/s (the PIC18F258's slowest at 40 MHz is about 12 kbit/s).
uint64_t parse_bitrate(const std::string &v) {
    double bps = parse_positive("--can-bitrate", v);
    double ns = 1e9 / bps;
    if (bps > 1e6 || bps < 1e3 || ns != std::floor(ns))
        throw UsageError("--can-bitrate wants 1000 to 1000000 bit/s with a whole number of ns per bit, not '" + v +
                         "'");
    return static_cast<uint64_t>(ns);
}

// The model's range: above 64 MHz is beyond any PIC18; below 1 Hz a Tcy no
// longer fits its picosecond count.
double parse_fosc(const std::string &v) {
    double hz = parse_positive("--fosc", v);
    if (hz < 1 || hz > 64e6)
        throw UsageError("--fosc wants a frequency from 1 Hz to 64 MHz, not '" + v + "'");
    return hz;
}

// --usart-pty takes an optional PATH: the next argument, unless it is an
// option or a firmware file.
bool is_pty_link(const std::vector<std::string> &args, std::size_t i) {
    if (i >= args.size())
        return false;
    const std::string &v = args[i];
    return !v.empty() && v[0] != '-' && !(v.size() > 3 && v.compare(v.size() - 3, 3, ".so") == 0);
}

std::vector<std::string> split_commas(const std::string &v) {
    std::vector<std::string> out;
    std::size_t start = 0;
    for (;;) {
        std::size_t comma = v.find(',', start);
        std::string item = v.substr(start, comma - start);
        if (item.empty())
            throw UsageError("--trace wants pin names separated by commas, like RC0,RC1");
        if (std::find(out.begin(), out.end(), item) != out.end())
            throw UsageError("--trace names " + item + " twice");
        out.push_back(item);
        if (comma == std::string::npos)
            return out;
        start = comma + 1;
    }
}

void check(const RunnerOptions &o) {
    if (o.help)
        return;
    if (o.firmware.empty())
        throw UsageError("no firmware given (see --help)");
    if (o.cycles && o.seconds)
        throw UsageError(o.usart_pty ? "give at most one of --cycles N and --seconds S"
                                     : "give exactly one of --cycles N and --seconds S");
    if (!o.cycles && !o.seconds && !o.usart_pty)
        throw UsageError("give exactly one of --cycles N and --seconds S");
    if (o.usart_baud && !o.usart_pty)
        throw UsageError("--usart-baud B needs --usart-pty");
    if (o.usart_baud && *o.usart_baud > o.fosc_hz / 16)
        throw UsageError("--usart-baud wants at most Fosc/16 (" + std::to_string(static_cast<long long>(o.fosc_hz / 16)) +
                         " at this --fosc), not " + std::to_string(static_cast<long long>(*o.usart_baud)));
    if (!o.can_bit_ns && (!o.can_faults.empty() || !o.can_log.empty()))
        throw UsageError("--can-fault and --can-log need --can-bitrate BPS");
    if (o.vcd_path.empty() != o.trace_pins.empty())
        throw UsageError("--vcd FILE and --trace PINS go together");
    if (o.seconds && *o.seconds * o.fosc_hz / 4.0 > 1.8e19)
        throw UsageError("--seconds is more than 2^64 instruction cycles at this --fosc");
}

} // namespace

RunnerOptions parse_options(const std::vector<std::string> &args) {
    RunnerOptions o;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string &a = args[i];
        auto value = [&]() -> const std::string & {
            if (i + 1 >= args.size())
                throw UsageError(a + " needs a value");
            return args[++i];
        };
        if (a == "--help" || a == "-h")
            o.help = true;
        else if (a == "--cycles")
            o.cycles = parse_count(a, value());
        else if (a == "--seconds")
            o.seconds = parse_positive(a, value());
        else if (a == "--fosc")
            o.fosc_hz = parse_fosc(value());
        else if (a == "--vcd")
            o.vcd_path = value();
        else if (a == "--trace")
            o.trace_pins = split_commas(value());
        else if (a == "--json")
            o.json = true;
        else if (a == "--no-spin-ff")
            o.spin_fast_forward = false;
        else if (a == "--usart-pty") {
            o.usart_pty = true;
            if (is_pty_link(args, i + 1))
                o.usart_pty_link = args[++i];
        } else if (a == "--usart-baud")
            o.usart_baud = parse_positive(a, value());
        else if (a == "--pace")
            o.pace = parse_pace(value());
        else if (a == "--can-bitrate")
            o.can_bit_ns = parse_bitrate(value());
        else if (a == "--can-fault") {
            o.can_faults.push_back(value());
            try {
                can::parse_fault(o.can_faults.back());
            } catch (const can::FaultSpecError &e) {
                throw UsageError(e.what());
            }
        } else if (a == "--can-log")
            o.can_log = value();
        else if (a.size() > 1 && a[0] == '-')
            throw UsageError("unknown option '" + a + "' (see --help)");
        else
            o.firmware.push_back(a);
    }
    check(o);
    return o;
}

const char *usage_text() {
    return R"(usage: pic18sim FIRMWARE.so [FIRMWARE2.so ...] (--cycles N | --seconds S) [options]
       pic18sim FIRMWARE.so --usart-pty [PATH] [--cycles N | --seconds S] [options]

Runs one simulated PIC18F258 per firmware file (built with pic18-cc), all on
one timeline, and prints a summary: simulated and wall time, simulated cycles
per second, per-ISR statistics and lost interrupts, and with a CAN bus each
node's TEC/REC, state and frames.

  --cycles N       run N instruction cycles (Tcy) of every MCU (1e9 accepted)
  --seconds S      run S seconds of simulated time
  --fosc HZ        oscillator frequency after the PLL (default 40000000:
                   10 MHz crystal, HS-PLL; Tcy = 4/Fosc)
  --vcd FILE       write the traced pins' waveforms to FILE (VCD, 1 Tcy units;
                   signals named mcuN_PIN); needs --trace
  --trace PINS     pins to record on every MCU, e.g. RC0,RC1 (RA0-RA5,
                   RB0-RB7, RC0-RC7)
  --json           print the summary as one JSON object (keys: docs/runner.md)
  --no-spin-ff     do not fast-forward side-effect-free spin loops (slower;
                   results are identical)
  --usart-pty [PATH]
                   connect mcu0's USART (RC6 TX, RC7 RX) to a new pseudo-
                   terminal, print its name on stderr, and with PATH make a
                   symlink to it there; without --cycles/--seconds the run
                   lasts until SIGINT/SIGTERM
  --usart-baud B   the far end's baud rate (default: the firmware's own rate,
                   exactly); a mismatch acts as on a real line
  --pace FACTOR    keep simulated time at FACTOR x wall-clock time (1 = real
                   time, the default with --usart-pty; 0 = as fast as possible,
                   the default otherwise)
  --can-bitrate BPS
                   join every MCU's CAN module (CANTX RB2, CANRX RB3) to one
                   CAN bus at BPS bit/s (at most 1000000, whole ns per bit);
                   node N is mcuN; BRGCON1-3 must give the same bit time
  --can-fault SPEC add a fault to the bus (repeatable), e.g. bitflip:t=1.5ms,
                   bitflip:p=1e-4:seed=7, disconnect:node=1:from=10ms,
                   noack, babble:node=0:id=0x7FF, stuck-dominant:from=1ms:to=2ms
                   (grammar: docs/can-bus.md); needs --can-bitrate
  --can-log FILE   write every frame the bus delivered to FILE in candump
                   format with simulated time; needs --can-bitrate
  -h, --help       this text

Exit status: 0 on success, 1 on a firmware fault or a bad firmware file,
2 on a usage error.
)";
}

} // namespace pic18
