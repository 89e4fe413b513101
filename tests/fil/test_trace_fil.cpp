// Tracing real firmware window by window (io/vcd_stream.h): the file is the
// one the whole recording gives, and the recorders hold one window's edges
// however long the run.
#include "fil_support.h"
#include "io/vcd_stream.h"
#include "mcu/system.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>
#include <string>

using namespace pic18;
using namespace pic18::test;

// Two MCUs toggling RC0 every 256 and every 1024 Tcy run one after the
// other inside each window, so their edges arrive out of time order.
TEST(TraceFirmware, StreamedVcdOfTwoMcusIsTheWholeRecordingsVcd) {
    System sys;
    sys.add(config(true, "mcu0"), firmware("t0_toggle"));
    sys.add(config(true, "mcu1"), firmware("t0_toggle_ps4"));
    Pin &p0 = sys.mcus()[0]->pin("RC0"), &p1 = sys.mcus()[1]->pin("RC0");
    EdgeRecorder s0(p0, "mcu0_RC0"), s1(p1, "mcu1_RC0"), w0(p0, "mcu0_RC0"), w1(p1, "mcu1_RC0");
    std::ostringstream streamed, whole;
    VcdStream vcd(streamed, sys.mcus()[0]->tcy_ps(), {&s0, &s1}, {});
    while (sys.now() < 1'000'000) {
        sys.run_until(sys.now() + System::kDefaultWindow);
        vcd.write_before(sys.now());
        s0.discard_before(sys.now());
        s1.discard_before(sys.now());
    }
    vcd.finish(sys.now());
    write_vcd(whole, sys.mcus()[0]->tcy_ps(), {&w0, &w1}, sys.now());
    EXPECT_EQ(streamed.str(), whole.str());
    EXPECT_GE(w0.edges().size(), 1'000'000u / 256 - 1);
    EXPECT_GE(w1.edges().size(), 1'000'000u / 1024 - 1);
}

// 10 s at 40 MHz: 10^8 / 256 = 390 625 edges pass through the recorder, and
// a window of 10 000 Tcy holds at most floor(9999 / 256) + 1 = 40 of them.
TEST(TraceFirmware, ALongTracedRunHoldsOneWindowOfEdges) {
    constexpr uint64_t kRun = 100'000'000;
    System sys;
    sys.add(config(), firmware("t0_toggle"));
    EdgeRecorder rc0(sys.mcus()[0]->pin("RC0"), "mcu0_RC0");
    std::ostringstream out;
    VcdStream vcd(out, sys.mcus()[0]->tcy_ps(), {&rc0}, {});
    std::size_t peak = 0, total = 0;
    while (sys.now() < kRun) {
        sys.run_until(sys.now() + System::kDefaultWindow);
        peak = std::max(peak, rc0.edges().size());
        total += rc0.edges().size();
        vcd.write_before(sys.now());
        rc0.discard_before(sys.now());
    }
    vcd.finish(sys.now());
    EXPECT_LE(peak, 40u);
    EXPECT_GE(total, kRun / 256 - 1);
    EXPECT_LE(total, kRun / 256);
    std::string text = out.str();
    EXPECT_EQ(static_cast<std::size_t>(std::count(text.begin(), text.end(), '#')), total + 2)
        << "one time stamp per edge, plus #0 and the end";
}
