// Servo sensing through the multiplexer (docs/slave-firmware.md, F5-F8):
// positions reported in sensor packet 0 against the simulated servos'
// angles, with the nominal settling and with variants that select the
// servo only ADC_SETTLE_TCY before the conversion starts.
#include "slave_support.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace pic18;
using namespace pic18::test;

namespace {

struct Reading {
    std::array<int, 3> reported;
    std::array<double, 3> actual;
    uint8_t state;
};

// Calibrated with all three servos at 0 degrees (one voltage on every
// line, so settling cannot bias the offsets), then moved apart; the reply
// to a packet sent after they settled.
Reading read_after_move(const std::string &firmware, std::array<int, 3> deg) {
    SlaveRig rig(rig_config(firmware));
    rig.master().actuate(0, 0, kOpenLoop, {0, 0, 0});
    rig.run_for_ms(kCalibratedMs);
    rig.master().actuate(rig.now(), 0, kOpenLoop, deg);
    rig.run_for_ms(1500);
    rig.master().actuate(rig.now(), 0, kOpenLoop, deg);
    rig.run_for_ms(5);
    auto s0 = rig.master().last_sensor0(0);
    EXPECT_TRUE(s0.has_value());
    Reading r{};
    if (!s0)
        return r;
    r.reported = s0->position_deg;
    r.state = s0->state;
    for (int i = 0; i < 3; ++i)
        r.actual[static_cast<std::size_t>(i)] = rig.servo(i).angle_deg(s0->cycle);
    return r;
}

double worst_error(const Reading &r) {
    double worst = 0;
    for (std::size_t i = 0; i < 3; ++i)
        worst = std::max(worst, std::fabs(r.reported[i] - r.actual[i]));
    return worst;
}

} // namespace

// Nominal: the next servo is selected by the ADC interrupt, ~180 us before
// its conversion; each line reads within the converter's 0.88-degree LSb.
TEST(SlaveSensing, NominalSettlingReadsTheServosWithinOneDegree) {
    Reading r = read_after_move("slave_nominal", {-45, 30, 60});
    EXPECT_TRUE(r.state & STATE_CALIBRATED);
    for (std::size_t i = 0; i < 3; ++i)
        EXPECT_NEAR(r.reported[i], r.actual[i], 1.0) << "servo " << i;
    RecordProperty("nominal_worst_error_deg", std::to_string(worst_error(r)));
}

// Selected only ADC_SETTLE_TCY before GO, a line still carries part of the
// previous one on the hold capacitor (tau = 120 pF x 10.6 kOhm = 12.7 Tcy):
// servo 1 after servo 0 (-45) and servo 2 after servo 1 (+30) read low,
// and the period's minimum keeps the low reading.  The error shrinks as the
// settling grows and is gone at 20 us.
TEST(SlaveSensing, ShortSettlingReadsAWrongPosition) {
    const std::array<int, 3> deg{-45, 30, 60};
    Reading s10 = read_after_move("slave_settle10", deg);
    Reading s20 = read_after_move("slave_settle20", deg);
    Reading s40 = read_after_move("slave_settle40", deg);
    Reading s200 = read_after_move("slave_settle200", deg);
    EXPECT_GT(worst_error(s10), 30.0);
    EXPECT_GT(worst_error(s20), 10.0);
    EXPECT_GT(worst_error(s40), 2.0);
    EXPECT_LT(worst_error(s200), 1.0);
    EXPECT_GT(worst_error(s10), worst_error(s20));
    EXPECT_GT(worst_error(s20), worst_error(s40));
    for (const Reading *r : {&s10, &s20, &s40})
        for (std::size_t i = 1; i < 3; ++i)
            EXPECT_LT(r->reported[i], r->actual[i] - 1.0) << "servo " << i << " reads low";
    RecordProperty("settle_10_20_40_200_worst_error_deg",
                   std::to_string(worst_error(s10)) + " " + std::to_string(worst_error(s20)) + " " +
                       std::to_string(worst_error(s40)) + " " + std::to_string(worst_error(s200)));
}
