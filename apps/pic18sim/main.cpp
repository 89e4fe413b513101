// pic18sim: run one or more firmware files on simulated PIC18F258s.
#include "options.h"
#include "recorder.h"
#include "summary.h"
#include "system.h"

#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>

using namespace pic18;

namespace {

uint64_t run_length(const RunnerOptions &o) {
    if (o.cycles)
        return *o.cycles;
    double cycles = std::llround(*o.seconds * o.fosc_hz / 4.0);
    if (cycles < 1)
        throw UsageError("--seconds is shorter than one instruction cycle");
    return static_cast<uint64_t>(cycles);
}

std::vector<std::unique_ptr<EdgeRecorder>> attach_recorders(System &sys, const RunnerOptions &o) {
    std::vector<std::unique_ptr<EdgeRecorder>> out;
    for (auto &m : sys.mcus())
        for (const std::string &p : o.trace_pins)
            out.push_back(std::make_unique<EdgeRecorder>(m->pin(p), m->name() + "_" + p));
    return out;
}

void write_trace(const std::string &path, System &sys, const std::vector<std::unique_ptr<EdgeRecorder>> &recs,
                 uint64_t end) {
    std::ofstream f(path, std::ios::binary);
    if (!f)
        throw SimError("cannot write " + path);
    std::vector<const EdgeRecorder *> list;
    for (const auto &r : recs)
        list.push_back(r.get());
    write_vcd(f, sys.mcus().front()->tcy_ps(), list, end);
    if (!f.flush())
        throw SimError("error writing " + path);
}

int run(const RunnerOptions &o) {
    System sys;
    for (std::size_t i = 0; i < o.firmware.size(); ++i) {
        McuConfig c{"mcu" + std::to_string(i), o.fosc_hz, o.spin_fast_forward};
        sys.add(c, FirmwareImage::load(o.firmware[i]));
    }
    auto recorders = attach_recorders(sys, o);
    uint64_t cycles = run_length(o);
    auto t0 = std::chrono::steady_clock::now();
    sys.run_until(cycles);
    double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!o.vcd_path.empty())
        write_trace(o.vcd_path, sys, recorders, cycles);
    RunFigures fig{cycles, std::max(wall, 1e-9)};
    if (o.json)
        print_json_summary(std::cout, sys, fig);
    else
        print_text_summary(std::cout, sys, fig);
    return 0;
}

} // namespace

int main(int argc, char **argv) {
    try {
        RunnerOptions o = parse_options(std::vector<std::string>(argv + 1, argv + argc));
        if (o.help) {
            std::cout << usage_text();
            return 0;
        }
        return run(o);
    } catch (const UsageError &e) {
        std::cerr << "pic18sim: " << e.what() << "\n";
        return 2;
    } catch (const std::exception &e) {
        std::cerr << "pic18sim: " << e.what() << "\n";
        return 1;
    }
}
