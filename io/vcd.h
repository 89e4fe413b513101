// VcdWriter: writes a Value Change Dump (IEEE 1364-2005 section 18) that GTKWave and
// PulseView/sigrok-cli (libsigrok 0.5.2) open.
//
// File layout, fixed so that the same calls give a byte-identical file:
//   $version pic18sim $end / $timescale <1|10|100> <s|ms|us|ns|ps> $end (no $date: it would
//   break determinism) / one "$scope module pic18sim" holding every variable /
//   $enddefinitions / "#start $dumpvars <value of each variable at start> $end" / then one
//   "#<time>" line per time at which some value changed, followed by those changes.
//
// Rules:
// * Declare every variable before the first change() or finish(): logic_error otherwise.
// * Names are flat: every character outside [A-Za-z0-9_] becomes '_' and a name that does not
//   start with a letter or '_' gets a leading '_' ("mcu0.RC0" -> "mcu0_RC0"). libsigrok 0.5.2
//   ignores $scope and GTKWave uses '.' between scope levels, so flat names show the same in
//   both. Two variables whose names sanitise alike: invalid_argument.
// * Identifier codes are "!", "\"", ... "~", then two characters, and so on (printable 33-126).
// * Times are in units of the timescale and must not decrease: logic_error otherwise.
// * A handle not returned by add_*(): out_of_range; change() on a real or change_real() on a
//   wire, or a wire value other than 0, 1, X: invalid_argument.
// * Several changes of one variable at one time: the last one wins, and nothing is written if
//   it equals the value before that time. A change to the current value writes nothing.
//   Changes at the start time (0 unless given) set the value that $dumpvars shows; times
//   before it are a logic_error, so a file can show a window of a longer run.
// * finish(end) writes "#end" so that viewers show the run up to its end (sigrok draws a value
//   only up to the next timestamp). The destructor finishes at the last change's time if
//   finish() was not called.
//
// For PulseView/sigrok-cli: libsigrok reads only the wires and skips real variables (checked
// with Debian 12's libsigrok 0.5.2: 200 wires and a real read correctly); upstream 0.5.2 is
// documented to take at most 64 wires, so keep files meant for it at 64 or fewer. The sample
// rate is 1/timescale, so a long run at 100 ns wants sigrok's `-I vcd:downsample=N`.
#pragma once

#include <cstdint>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

namespace pic18 {

class VcdWriter {
public:
    static constexpr int X = -1; // unknown wire value, written as 'x'

    // timescale_ps: 1, 10 or 100 times ps, ns, us, ms or s (100000 = "100 ns", one Tcy at
    // 40 MHz); any other value is invalid_argument.
    VcdWriter(std::ostream &out, uint64_t timescale_ps, uint64_t start_time = 0);
    ~VcdWriter();
    VcdWriter(const VcdWriter &) = delete;
    VcdWriter &operator=(const VcdWriter &) = delete;

    // Return the variable's handle for change()/change_real().
    int add_wire(std::string_view name, int initial = X); // initial: 0, 1 or X
    int add_real(std::string_view name, double initial = 0.0);

    void change(uint64_t time, int var, int value); // value: 0, 1 or X
    void change_real(uint64_t time, int var, double value);
    void finish(uint64_t end_time);

private:
    struct Var {
        std::string name;
        std::string id;
        bool real;
        std::string written;  // value as of the last "#time" written
        std::string pending;  // value as of the current time
        bool touched = false; // changed at the current time
    };

    int add(std::string_view name, bool real, std::string initial);
    void set(uint64_t time, int var, bool real, std::string value);
    void advance(uint64_t time);
    void flush();
    void write_changes();
    void write_header();
    void write_value(Var &v);

    std::ostream &out_;
    std::string timescale_;
    std::vector<Var> vars_;
    std::vector<int> touched_; // vars changed at time_, in order of first change
    uint64_t time_ = 0;
    uint64_t last_stamp_ = 0; // time of the last "#time" written
    bool started_ = false;    // a change or finish() was called: no more variables
    bool header_written_ = false;
    bool finished_ = false;
};

} // namespace pic18
