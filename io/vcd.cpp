#include "io/vcd.h"

#include <algorithm>
#include <charconv>
#include <stdexcept>

namespace pic18 {
namespace {

// "1 ps" .. "100 s"; VCD allows only magnitudes 1, 10 and 100.
std::string timescale_text(uint64_t ps) {
    static constexpr const char *units[] = {"ps", "ns", "us", "ms", "s"};
    for (const char *unit : units) {
        for (uint64_t magnitude : {1, 10, 100}) {
            if (ps == magnitude)
                return std::to_string(magnitude) + " " + unit;
        }
        if (ps % 1000 != 0)
            break;
        ps /= 1000;
    }
    throw std::invalid_argument("VcdWriter: timescale must be 1, 10 or 100 times ps, ns, us, ms or s, given in ps "
                                "(e.g. 100000 for 100 ns)");
}

std::string sanitise(std::string_view name) {
    std::string out;
    for (char c : name) {
        bool ok = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
        out += ok ? c : '_';
    }
    if (out.empty() || (out[0] >= '0' && out[0] <= '9'))
        out.insert(out.begin(), '_');
    return out;
}

// Bijective base 94 over '!'..'~', least significant first: every index gets its own code
// and the first 94 get one character.
std::string id_code(size_t index) {
    std::string id;
    for (;;) {
        id += static_cast<char>('!' + index % 94);
        if (index < 94)
            return id;
        index = index / 94 - 1;
    }
}

std::string wire_text(int value) {
    switch (value) {
    case 0: return "0";
    case 1: return "1";
    case VcdWriter::X: return "x";
    }
    throw std::invalid_argument("VcdWriter: a wire value is 0, 1 or VcdWriter::X");
}

// Shortest text that reads back as the same double, independent of the locale.
std::string real_text(double value) {
    char buf[32];
    auto end = std::to_chars(buf, buf + sizeof buf, value).ptr;
    return "r" + std::string(buf, end);
}

} // namespace

VcdWriter::VcdWriter(std::ostream &out, uint64_t timescale_ps, uint64_t start_time)
    : out_(out), timescale_(timescale_text(timescale_ps)), time_(start_time), last_stamp_(start_time) {}

VcdWriter::~VcdWriter() {
    if (finished_)
        return;
    try {
        finish(time_);
    } catch (...) {
        // Only a stream set to throw gets here, and a destructor must not throw.
    }
}

int VcdWriter::add_wire(std::string_view name, int initial) { return add(name, false, wire_text(initial)); }

int VcdWriter::add_real(std::string_view name, double initial) { return add(name, true, real_text(initial)); }

int VcdWriter::add(std::string_view name, bool real, std::string initial) {
    if (started_)
        throw std::logic_error("VcdWriter: variables must be added before the first change");
    std::string flat = sanitise(name);
    auto same = [&](const Var &v) { return v.name == flat; };
    if (std::any_of(vars_.begin(), vars_.end(), same))
        throw std::invalid_argument("VcdWriter: duplicate variable name " + flat);
    vars_.push_back(Var{flat, id_code(vars_.size()), real, "", std::move(initial)});
    return static_cast<int>(vars_.size() - 1);
}

void VcdWriter::change(uint64_t time, int var, int value) { set(time, var, false, wire_text(value)); }

void VcdWriter::change_real(uint64_t time, int var, double value) { set(time, var, true, real_text(value)); }

void VcdWriter::set(uint64_t time, int var, bool real, std::string value) {
    Var &v = vars_.at(static_cast<size_t>(var));
    if (v.real != real)
        throw std::invalid_argument("VcdWriter: change() is for wires, change_real() for reals");
    advance(time);
    v.pending = std::move(value);
    if (!v.touched) {
        v.touched = true;
        touched_.push_back(var);
    }
}

void VcdWriter::finish(uint64_t end_time) {
    advance(end_time);
    flush();
    if (time_ > last_stamp_)
        out_ << '#' << time_ << '\n';
    out_.flush();
    finished_ = true;
}

// Moves the current time to `time`, writing what changed at the current time first.
void VcdWriter::advance(uint64_t time) {
    if (finished_)
        throw std::logic_error("VcdWriter: used after finish()");
    if (time < time_)
        throw std::logic_error("VcdWriter: time " + std::to_string(time) + " is before the current time " +
                               std::to_string(time_));
    started_ = true;
    if (time > time_) {
        flush();
        time_ = time;
    }
}

// Writes the changes made at time_ (the whole header and $dumpvars the first time).
void VcdWriter::flush() {
    if (header_written_)
        write_changes();
    else
        write_header();
    for (int i : touched_)
        vars_[static_cast<size_t>(i)].touched = false;
    touched_.clear();
}

// "#time" and the touched variables whose value differs from the one last written, if any.
void VcdWriter::write_changes() {
    for (int i : touched_) {
        Var &v = vars_[static_cast<size_t>(i)];
        if (v.pending == v.written)
            continue;
        if (last_stamp_ != time_)
            out_ << '#' << time_ << '\n';
        last_stamp_ = time_;
        write_value(v);
    }
}

void VcdWriter::write_header() {
    out_ << "$version pic18sim $end\n"
         << "$timescale " << timescale_ << " $end\n"
         << "$scope module pic18sim $end\n";
    for (const Var &v : vars_)
        out_ << "$var " << (v.real ? "real 64 " : "wire 1 ") << v.id << ' ' << v.name << " $end\n";
    out_ << "$upscope $end\n$enddefinitions $end\n#" << last_stamp_ << "\n$dumpvars\n";
    for (Var &v : vars_)
        write_value(v);
    out_ << "$end\n";
    header_written_ = true;
}

void VcdWriter::write_value(Var &v) {
    out_ << v.pending << (v.real ? " " : "") << v.id << '\n';
    v.written = v.pending;
}

} // namespace pic18
