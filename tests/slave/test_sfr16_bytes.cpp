// The slave program built with SFR16_BYTES (docs/slave-firmware.md, F22):
// Timer0, Timer1 and ADRES accessed byte by byte, as in the SDCC build for
// the real part (pic18-cc --hex), here built for the simulator.  Its
// reloads, with their own read-to-write constant, must give the nominal
// build's PWM edges and conversion starts to the cycle, and it must read
// what the nominal build reads.
#include "slave_support.h"

#include "pic18/sfr_map.h"

#include <gtest/gtest.h>

#include <memory>

using namespace pic18;
using namespace pic18::test;

namespace {

struct Observed {
    std::array<std::vector<Pulse>, 3> pwm;
    std::vector<uint64_t> servo_gos; // GO of a servo line's conversion
    std::vector<SensorPacket0> sensor0;
    std::vector<SensorPacket1> sensor1;
};

// Calibration, then one second of polls with moves between them.
Observed observe(const std::string &firmware) {
    SlaveRigConfig c = rig_config(firmware);
    c.leg = true; // force sensors under load
    SlaveRig rig(c);
    MasterStandin &master = rig.master();
    master.actuate(0, 0, kOpenLoop, {-45, 30, 60});
    rig.run_for_ms(kCalibratedMs);
    PwmRecorders rec(rig);
    Observed o;
    auto input = std::make_shared<int>(0);
    Mcu &m = rig.mcu();
    m.bus().set_tracer([&m, &o, input](const SfrAccess &a) {
        if (a.write && a.addr == sfr::LATC)
            *input = (a.value & PIN_MUX_MASK) >> PIN_MUX_SHIFT;
        else if (a.write && a.addr == sfr::ADCON0 && (a.value & 0x04) && *input < 3)
            o.servo_gos.push_back(m.now());
    });
    const std::array<std::array<int, 3>, 4> moves{{{-45, 30, 60}, {10, -80, 89}, {-90, 0, 90}, {33, 33, -33}}};
    for (int k = 0; k < 20; ++k) {
        master.actuate(rig.now(), 0, kOpenLoop, moves[static_cast<std::size_t>(k / 5)]);
        master.set_param(rig.now(), 0, PARAM_KP, {16, 16, 16});
        rig.run_for_ms(50);
    }
    m.bus().set_tracer(nullptr);
    for (int i = 0; i < 3; ++i)
        o.pwm[static_cast<std::size_t>(i)] = pulses(rec[i]);
    o.sensor0 = master.sensor0();
    o.sensor1 = master.sensor1();
    EXPECT_EQ(m.irq().lost(Irq::TMR0), 0u) << firmware;
    EXPECT_EQ(m.irq().lost(Irq::TMR1), 0u) << firmware;
    EXPECT_EQ(m.irq().lost(Irq::TMR2), 0u) << firmware;
    return o;
}

} // namespace

TEST(SlaveSfr16Bytes, ByteAccessKeepsEveryEdgeAndReading) {
    Observed nominal = observe("slave_nominal"), bytes = observe("slave_sfr16_bytes");
    for (std::size_t i = 0; i < 3; ++i) {
        ASSERT_GE(bytes.pwm[i].size(), 49u) << "channel " << i;
        ASSERT_EQ(bytes.pwm[i].size(), nominal.pwm[i].size()) << "channel " << i;
        for (std::size_t k = 0; k < bytes.pwm[i].size(); ++k) {
            EXPECT_EQ(bytes.pwm[i][k].rise, nominal.pwm[i][k].rise) << "channel " << i << " pulse " << k;
            EXPECT_EQ(bytes.pwm[i][k].fall, nominal.pwm[i][k].fall) << "channel " << i << " pulse " << k;
            if (k) {
                EXPECT_EQ(bytes.pwm[i][k].rise - bytes.pwm[i][k - 1].rise, kPeriodTcy) << "channel " << i;
            }
        }
    }
    // 87 a period, 2000 Tcy apart (F5): the Timer0 reload with its carry.
    ASSERT_GE(bytes.servo_gos.size(), 49u * 87u);
    EXPECT_EQ(bytes.servo_gos, nominal.servo_gos);
    // The readings: positions, currents and force sensors from the ADRESL/H pairs.
    ASSERT_EQ(bytes.sensor0.size(), 21u); // the start-up packet and 20 polls
    ASSERT_EQ(bytes.sensor0.size(), nominal.sensor0.size());
    ASSERT_EQ(bytes.sensor1.size(), nominal.sensor1.size());
    for (std::size_t k = 0; k < bytes.sensor0.size(); ++k) {
        EXPECT_EQ(bytes.sensor0[k].state, nominal.sensor0[k].state) << "packet " << k;
        EXPECT_EQ(bytes.sensor0[k].position_deg, nominal.sensor0[k].position_deg) << "packet " << k;
        EXPECT_EQ(bytes.sensor0[k].current, nominal.sensor0[k].current) << "packet " << k;
    }
    for (std::size_t k = 0; k < bytes.sensor1.size(); ++k) {
        EXPECT_EQ(bytes.sensor1[k].velocity_deg_s, nominal.sensor1[k].velocity_deg_s) << "packet " << k;
        EXPECT_EQ(bytes.sensor1[k].special, nominal.sensor1[k].special) << "packet " << k;
    }
}
