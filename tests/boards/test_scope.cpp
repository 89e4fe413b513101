// The scope's pure parts: PWM statistics from edges, the picture and its
// PNG (decoded here with libpng), rasterising traces into columns, the
// plot's lanes and time axis, the options; and the analog recorder behind
// its analog traces.
#include "io/recorder.h"
#include "io/vcd_stream.h"
#include "scope/bench.h"
#include "scope/options.h"
#include "scope/plot.h"
#include "scope/png.h"
#include "scope/pwm_stats.h"
#include "scope/raster.h"
#include "slave_pins.h"

#include <gtest/gtest.h>
#include <png.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

using namespace scope;
using pic18::Edge;

namespace {

// The PNG decoded by libpng to 8-bit RGB rows.
struct Decoded {
    int width = 0, height = 0;
    std::vector<uint8_t> rgb;
    Rgb at(int x, int y) const {
        std::size_t i =
            3 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x));
        return {rgb[i], rgb[i + 1], rgb[i + 2]};
    }
};

Decoded decode(const Bytes &png) {
    png_image im{};
    im.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_memory(&im, png.data(), png.size()))
        throw std::runtime_error(im.message);
    im.format = PNG_FORMAT_RGB;
    Decoded d{static_cast<int>(im.width), static_cast<int>(im.height), std::vector<uint8_t>(PNG_IMAGE_SIZE(im))};
    if (!png_image_finish_read(&im, nullptr, d.rgb.data(), 0, nullptr))
        throw std::runtime_error(im.message);
    return d;
}

// Text is black ink, anti-aliased; no trace colour is this dark.
bool is_dark(Rgb c) { return std::max({c[0], c[1], c[2]}) < 100; }

std::string message(const std::vector<std::string> &args) {
    try {
        parse_options(args);
    } catch (const UsageError &e) {
        return e.what();
    }
    return "no error";
}

} // namespace

TEST(PwmStats, PeriodsWidthsAndJitterInCycles) {
    std::vector<Edge> e{{100, true}, {110, false}, {300, true}, {313, false}, {502, true}, {512, false}};
    PwmStats s = pwm_stats(false, e);
    EXPECT_EQ(s.period.count, 2u);
    EXPECT_EQ(s.period.min, 200u);
    EXPECT_EQ(s.period.max, 202u);
    EXPECT_DOUBLE_EQ(s.period.mean, 201);
    EXPECT_EQ(s.period.jitter(), 2u);
    EXPECT_EQ(s.width.count, 3u);
    EXPECT_EQ(s.width.min, 10u);
    EXPECT_EQ(s.width.max, 13u);
    EXPECT_DOUBLE_EQ(s.width.mean, 11);
}

TEST(PwmStats, APinHighFromTheStartHasNoFirstWidth) {
    PwmStats s = pwm_stats(true, {{50, false}, {100, true}, {120, false}});
    EXPECT_EQ(s.width.count, 1u);
    EXPECT_EQ(s.width.min, 20u);
    EXPECT_EQ(s.period.count, 0u);
    PwmStats none = pwm_stats(false, {});
    EXPECT_EQ(none.width.count, 0u);
    EXPECT_EQ(none.period.jitter(), 0u);
}

// A white picture with two rectangles: libpng reads back its size and
// every pixel, and an RGB picture gives an 8-bit RGB PNG (colour type 2).
TEST(Png, LibpngReadsBackEveryPixel) {
    Picture p(7, 5);
    auto cr = p.draw();
    cairo_set_source_rgb(cr.get(), 1, 1, 1);
    cairo_paint(cr.get());
    cairo_set_source_rgb(cr.get(), 1, 0, 0);
    cairo_rectangle(cr.get(), 1, 1, 2, 3);
    cairo_fill(cr.get());
    cairo_set_source_rgb(cr.get(), 0, 0, 1);
    cairo_rectangle(cr.get(), 6, 0, 1, 5);
    cairo_fill(cr.get());
    EXPECT_EQ(p.at(2, 3), (Rgb{255, 0, 0}));
    EXPECT_EQ(p.at(3, 3), (Rgb{255, 255, 255}));
    EXPECT_EQ(p.at(6, 4), (Rgb{0, 0, 255}));
    Bytes png = encode_png(p);
    // After the signature (8), IHDR's length and type (8), width and height (8):
    EXPECT_EQ(png[8 + 8 + 8], 8); // bit depth
    EXPECT_EQ(png[8 + 8 + 9], 2); // colour type: RGB
    Decoded d = decode(png);
    ASSERT_EQ(d.width, 7);
    ASSERT_EQ(d.height, 5);
    for (int y = 0; y < 5; ++y)
        for (int x = 0; x < 7; ++x)
            EXPECT_EQ(d.at(x, y), p.at(x, y)) << x << "," << y;
}

TEST(Png, BadPicturesAreRefused) {
    EXPECT_THROW(Picture(0, 1), std::invalid_argument);
    EXPECT_THROW(Picture(3, -1), std::invalid_argument);
    EXPECT_THROW(Picture(1, 1).at(1, 0), std::out_of_range);
}

// Ten columns of 10 cycles: an edge inside a column shows both levels.
TEST(Raster, DigitalColumnsShowTheLevelsOfEachColumn) {
    auto cols = digital_columns(false, {{25, true}, {30, false}, {75, true}}, {0, 100}, 10);
    std::string shape;
    for (const LevelSpan &s : cols)
        shape += s.low && s.high ? '|' : s.high ? '^' : '_';
    EXPECT_EQ(shape, "__|____|^^");
}

TEST(Raster, AnalogColumnsSpanTheirMinAndMax) {
    std::vector<pic18::AnalogSample> s{{0, 1.0}, {15, 3.0}, {17, 0.5}, {40, 2.0}};
    auto cols = analog_columns(s, {0, 50}, 5);
    EXPECT_DOUBLE_EQ(cols[0].min, 1.0);
    EXPECT_DOUBLE_EQ(cols[0].max, 1.0);
    EXPECT_DOUBLE_EQ(cols[1].min, 0.5);
    EXPECT_DOUBLE_EQ(cols[1].max, 3.0);
    EXPECT_DOUBLE_EQ(cols[2].max, 0.5);
    EXPECT_DOUBLE_EQ(cols[4].min, 0.5);
    EXPECT_DOUBLE_EQ(cols[4].max, 2.0);
    EXPECT_THROW(analog_columns({}, {0, 50}, 5), std::invalid_argument);
}

// A window of 50 cycles from cycle 50 over five columns: the level and the
// value held at its begin come from before it.
TEST(Raster, ColumnsOfAWindow) {
    auto cols = digital_columns(false, {{25, true}, {30, false}, {45, true}, {75, false}}, {50, 100}, 5);
    std::string shape;
    for (const LevelSpan &s : cols)
        shape += s.low && s.high ? '|' : s.high ? '^' : '_';
    EXPECT_EQ(shape, "^^|__");
    std::vector<pic18::AnalogSample> s{{0, 1.0}, {40, 2.0}, {50, 3.0}, {85, 0.5}};
    auto spans = analog_columns(s, {45, 95}, 5);
    EXPECT_DOUBLE_EQ(spans[0].min, 2.0);
    EXPECT_DOUBLE_EQ(spans[0].max, 3.0);
    EXPECT_DOUBLE_EQ(spans[1].max, 3.0);
    EXPECT_DOUBLE_EQ(spans[4].min, 0.5);
    EXPECT_THROW(digital_columns(false, {}, {50, 50}, 5), std::invalid_argument);
}

// The picture of whole recordings, as the bench builds it period by period.
Picture plot_of(const std::vector<PlotTrace> &traces, Window w, const std::string &title) {
    PlotColumns cols(traces, w);
    cols.take_before(w.end + 1);
    return render_plot(cols.lanes(), w, 100'000, title);
}

TEST(Plot, TickStepsAreOneTwoOrFive) {
    EXPECT_DOUBLE_EQ(tick_step(1.0), 0.1);
    EXPECT_DOUBLE_EQ(tick_step(0.5), 0.05);
    EXPECT_DOUBLE_EQ(tick_step(0.03), 0.005);
    EXPECT_NEAR(tick_step(0.0021), 0.0005, 1e-15);
}

// RC0 rises at cycle 500 of a 1000-cycle window over 1000 columns, so
// column x shows cycle x: low up to column 499, high from 500. The lane
// starts at row 20; high is drawn on rows 24-25, low on 40-41. servo0 is
// 1.0 V, then 2.0 V from cycle 600: its lane (row 48 on) scales 1.0..2.0 V
// to y 114.5..52.5, where the 1.5-pixel line covers rows 114 and 52 whole.
// The riser of the edge is in column 500, between the levels (row 33).
// Columns 250, 350, 750 and 850 are clear of the ticks (every 99.9 columns).
TEST(Plot, LanesForEachTrace) {
    pic18::Pin pin("RC0");
    pic18::EdgeRecorder rec(pin, "RC0");
    pin.drive_external(500, true);
    pic18::AnalogNet net("servo0");
    net.drive(0, 1.0, 100);
    pic18::AnalogRecorder a(net, "servo0", 10);
    net.drive(600, 2.0, 100);
    a.finish(1000);
    std::vector<PlotTrace> traces{{"RC0", &rec, nullptr}, {"servo0", nullptr, &a}};
    PlotColumns cols(traces, {0, 1000});
    cols.take_before(1001);
    std::vector<PlotLane> lanes = cols.lanes();
    ASSERT_EQ(lanes.size(), 2u);
    EXPECT_EQ(lanes[0].levels.size(), static_cast<std::size_t>(kPlotColumns));
    EXPECT_TRUE(lanes[0].values.empty());
    EXPECT_EQ(lanes[1].values.size(), static_cast<std::size_t>(kPlotColumns));
    EXPECT_DOUBLE_EQ(lanes[1].values.back().max, 2.0);
    Picture p = render_plot(lanes, {0, 1000}, 100'000, "t");
    EXPECT_EQ(p.width(), 100 + kPlotColumns + 16);
    EXPECT_EQ(p.height(), 20 + 28 + 72 + 30);
    const Rgb white{255, 255, 255};
    EXPECT_EQ(p.at(kPlotLeft + 250, 41), kDigitalInk);
    EXPECT_EQ(p.at(kPlotLeft + 250, 25), white);
    EXPECT_EQ(p.at(kPlotLeft + 750, 25), kDigitalInk);
    EXPECT_EQ(p.at(kPlotLeft + 750, 41), white);
    EXPECT_EQ(p.at(kPlotLeft + 500, 33), kDigitalInk); // the riser, in the first high column
    EXPECT_EQ(p.at(kPlotLeft + 499, 33), white);
    EXPECT_EQ(p.at(kPlotLeft + 350, 114), kAnalogInk);
    EXPECT_EQ(p.at(kPlotLeft + 350, 52), white);
    EXPECT_EQ(p.at(kPlotLeft + 850, 52), kAnalogInk);
    EXPECT_EQ(p.at(kPlotLeft + 850, 114), white);
}

// The names are drawn in the label column, the title above the lanes.
TEST(Plot, LabelsAreText) {
    pic18::Pin pin("RC0");
    pic18::EdgeRecorder rec(pin, "RC0");
    Picture p = plot_of({{"RC0", &rec, nullptr}}, {0, 1000}, "board slave");
    auto dark = [&p](int x0, int x1, int y0, int y1) {
        int n = 0;
        for (int y = y0; y < y1; ++y)
            for (int x = x0; x < x1; ++x)
                n += is_dark(p.at(x, y));
        return n;
    };
    EXPECT_GT(dark(0, kPlotLeft - 6, kPlotTop, kPlotTop + kDigitalLane), 10);
    EXPECT_GT(dark(kPlotLeft, kPlotLeft + 200, 0, kPlotTop), 20);
    EXPECT_EQ(dark(kPlotLeft + 300, kPlotLeft + 600, 0, kPlotTop), 0);
}

// Same traces, same bytes: the PNG depends on nothing but its inputs.
TEST(Plot, SameInputsGiveTheSameBytes) {
    pic18::Pin pin("RC1");
    pic18::EdgeRecorder rec(pin, "RC1");
    for (uint64_t c = 100; c < 100'000; c += 1'337)
        pin.drive_external(c, (c / 1'337) % 2 == 0);
    pic18::AnalogNet net("AN0");
    net.drive(
        0, [](uint64_t c) { return 1.5 + 0.5 * std::sin(static_cast<double>(c) * 1e-4); }, 100);
    pic18::AnalogRecorder a(net, "AN0", 10);
    a.finish(100'000);
    std::vector<PlotTrace> traces{{"RC1", &rec, nullptr}, {"AN0", nullptr, &a}};
    Bytes first = encode_png(plot_of(traces, {0, 100'000}, "twice"));
    Bytes second = encode_png(plot_of(traces, {0, 100'000}, "twice"));
    EXPECT_EQ(first, second);
    EXPECT_NE(first, encode_png(plot_of(traces, {0, 100'000}, "thrice")));
    EXPECT_EQ(decode(first).width, 100 + kPlotColumns + 16);
}

TEST(ScopeOptions, DefaultsAndValues) {
    ScopeOptions o = parse_options({});
    EXPECT_EQ(o.board, "slave");
    EXPECT_DOUBLE_EQ(o.seconds, 4.0);
    EXPECT_EQ(o.signals.front(), "RC0");
    o = parse_options({"--board", "slave-silent", "--seconds", "0.25", "--trace", "RA5,FL,servo2", "--scu", "7",
                       "--vcd", "a.vcd", "--png", "a.png", "--firmware", "f.so", "--no-spin-ff"});
    EXPECT_EQ(o.board, "slave-silent");
    EXPECT_DOUBLE_EQ(o.seconds, 0.25);
    EXPECT_EQ(o.signals, (std::vector<std::string>{"RA5", "FL", "servo2"}));
    EXPECT_EQ(o.scu, 7);
    EXPECT_EQ(o.vcd_path, "a.vcd");
    EXPECT_EQ(o.png_path, "a.png");
    EXPECT_EQ(o.firmware, "f.so");
    EXPECT_FALSE(o.spin_fast_forward);
}

TEST(ScopeOptions, BadOptionsSayWhy) {
    EXPECT_EQ(message({"--frob"}), "unknown option '--frob' (see --help)");
    EXPECT_EQ(message({"--seconds", "0"}), "--seconds wants a number of seconds > 0 and at most 3600, not '0'");
    EXPECT_EQ(message({"--seconds", "1x"}), "--seconds wants a number of seconds > 0 and at most 3600, not '1x'");
    EXPECT_EQ(message({"--seconds"}), "--seconds needs a value (see --help)");
    EXPECT_EQ(message({"--board", "master"}), "unknown board 'master' (boards: slave, slave-silent, robot)");
    EXPECT_EQ(message({"--scu", "8"}), "--scu wants an SCU id 0..7, not '8'");
    EXPECT_EQ(message({"--trace", "RC0,RA6"}).substr(0, 32), "unknown signal 'RA6' in --trace ");
    EXPECT_EQ(message({"--trace", "RC0,"}).substr(0, 29), "unknown signal '' in --trace ");
    EXPECT_EQ(message({"--trace", "FL,FL"}), "signal 'FL' is named twice in --trace");
    EXPECT_EQ(message({"stray"}), "unknown option 'stray' (see --help)");
}

// -h and --help ask for the text, which lists every option; a repeated
// option's last value wins.
TEST(ScopeOptions, HelpAndRepeats) {
    EXPECT_TRUE(parse_options({"-h"}).help);
    EXPECT_TRUE(parse_options({"--seconds", "1", "--help"}).help);
    std::string help = usage_text();
    for (const char *o : {"--board NAME", "--seconds S", "--from S", "--to S", "--vcd FILE", "--png FILE",
                          "--trace SIGNALS", "--firmware FILE", "--scu N", "--no-spin-ff", "-h, --help"})
        EXPECT_NE(help.find(o), std::string::npos) << o;
    EXPECT_EQ(help.rfind("usage: scope ", 0), 0u);
    EXPECT_DOUBLE_EQ(parse_options({"--seconds", "1", "--seconds", "2"}).seconds, 2);
}

// Unit prefixes on the robot board only; the default trace follows the board.
TEST(ScopeOptions, UnitPrefixesNameTheRobotsUnits) {
    ScopeOptions o = parse_options({"--board", "robot", "--trace", "u7.servo2,u0.RC0"});
    EXPECT_EQ(o.signals, (std::vector<std::string>{"u7.servo2", "u0.RC0"}));
    SignalName n = split_signal("robot", "u7.servo2");
    EXPECT_EQ(n.unit, 7);
    EXPECT_EQ(n.name, "servo2");
    EXPECT_EQ(split_signal("slave", "RB0").unit, 0);
    EXPECT_EQ(parse_options({"--board", "robot"}).signals.front(), "u0.RC0");
    EXPECT_EQ(parse_options({"--board", "robot"}).signals.size(), 12u);
    EXPECT_EQ(board_units("robot"), 8);
    EXPECT_EQ(board_units("slave-silent"), 1);
    EXPECT_EQ(message({"--board", "robot", "--trace", "RC0"}),
              "signal 'RC0' needs a unit prefix on board robot (u0.RC0 .. u7.RC0)");
    EXPECT_EQ(message({"--trace", "u1.FL"}),
              "signal 'u1.FL': board slave has one unit, name its signals plainly ('FL')");
    EXPECT_EQ(message({"--trace", "u9.FL", "--board", "robot"}), "signal 'u9.FL': board robot has units u0..u7");
    EXPECT_EQ(message({"--trace", "u1.XX", "--board", "robot"}).substr(0, 35), "unknown signal 'u1.XX' in --trace (");
    EXPECT_EQ(message({"--board", "robot", "--scu", "1"}),
              "--scu is for the one-unit boards; board robot has SCU ids 0..7");
}

TEST(ScopeOptions, TheWindowLiesInTheRun) {
    ScopeOptions o = parse_options({"--seconds", "2"});
    EXPECT_DOUBLE_EQ(o.from, 0);
    EXPECT_DOUBLE_EQ(o.to, 2);
    o = parse_options({"--to", "1.5", "--from", "1.48"});
    EXPECT_DOUBLE_EQ(o.from, 1.48);
    EXPECT_DOUBLE_EQ(o.to, 1.5);
    EXPECT_EQ(message({"--from", "4"}), "--from 4 is not before --to 4");
    EXPECT_EQ(message({"--from", "1", "--to", "0.5"}), "--from 1 is not before --to 0.5");
    EXPECT_EQ(message({"--to", "5"}), "--to 5 is past the run's end (--seconds 4)");
    EXPECT_EQ(message({"--from", "x"}), "--from wants a number of seconds >= 0 and at most 3600, not 'x'");
    EXPECT_EQ(message({"--to", "-0.1"}), "--to wants a number of seconds >= 0 and at most 3600, not '-0.1'");
    EXPECT_EQ(message({"--to"}), "--to needs a value (see --help)");
}

// A wave is sampled on the grid from the drive that was in force, even
// when the change comes later; constants only at their changes.
TEST(AnalogRecorder, SamplesTheDriveInForceOnTheGrid) {
    pic18::AnalogNet net("x");
    pic18::AnalogRecorder r(net, "x", 10);
    net.drive(5, 1.0, 100);
    net.drive(
        23, [](uint64_t c) { return static_cast<double>(c); }, 100);
    net.drive(47, 0.5, 100);
    net.release(60);
    r.finish(80);
    std::vector<std::pair<uint64_t, double>> got;
    for (const pic18::AnalogSample &s : r.samples())
        got.emplace_back(s.cycle, s.volts);
    EXPECT_EQ(got, (std::vector<std::pair<uint64_t, double>>{{0, 0}, {5, 1}, {23, 23}, {30, 30}, {40, 40}, {47, 0.5}}));
}

TEST(AnalogRecorder, VcdHasRealVariablesAfterTheWires) {
    pic18::Pin pin("RC0");
    pic18::EdgeRecorder e(pin, "RC0");
    pic18::AnalogNet net("AN0");
    net.drive(0, 1.5, 100);
    pic18::AnalogRecorder a(net, "AN0", 10);
    pin.drive_external(3, true);
    net.drive(3, 2.25, 100);
    a.finish(9);
    std::ostringstream out;
    pic18::write_vcd(out, 100'000, {&e}, {&a}, 9);
    std::string vcd = out.str();
    EXPECT_NE(vcd.find("$var wire 1 ! RC0 $end\n$var real 64 \" AN0 $end"), std::string::npos);
    EXPECT_NE(vcd.find("$dumpvars\n0!\nr1.5 \"\n$end"), std::string::npos);
    EXPECT_NE(vcd.find("#3\n1!\nr2.25 \"\n#9\n"), std::string::npos);
}

// A window's file starts at its begin with the values in force just
// before it and ends at its end; changes outside it are left out.
TEST(AnalogRecorder, VcdOfAWindow) {
    pic18::Pin pin("RC0");
    pic18::EdgeRecorder e(pin, "RC0");
    pic18::AnalogNet net("AN0");
    net.drive(0, 1.5, 100);
    pic18::AnalogRecorder a(net, "AN0", 10);
    pin.drive_external(3, true);
    net.drive(4, 2.25, 100);
    pin.drive_external(6, false);
    pin.drive_external(12, true);
    a.finish(20);
    std::ostringstream out;
    pic18::write_vcd(out, 100'000, {&e}, {&a}, 5, 10);
    std::string vcd = out.str();
    EXPECT_NE(vcd.find("$enddefinitions $end\n#5\n$dumpvars\n1!\nr2.25 \"\n$end\n#6\n0!\n#10\n"), std::string::npos)
        << vcd;
    EXPECT_EQ(vcd.find("#12"), std::string::npos);
    EXPECT_THROW(pic18::write_vcd(out, 100'000, {&e}, {&a}, 10, 10), std::invalid_argument);
}

// The bench's signal names reach the board's nets: servo lines and foot
// sensors on the multiplexer's inputs, AN0 at the pin, pins shared with the
// PWM table's recorders.
TEST(Bench, SignalsAreTheBoardsNets) {
    ScopeOptions o;
    o.board = "slave-silent";
    o.firmware = FIRMWARE_DIR "/boards_pwm3.so";
    o.signals = {"servo2", "FL", "AN0", "RC1"};
    Bench b(o);
    b.rig().set_foot_forces(0, {6, 0, 0, 0});
    b.run(1'000'000, {0, 1'000'000});
    ASSERT_EQ(b.traces().size(), 4u);
    const auto &servo2 = b.traces()[0].analog->samples();
    EXPECT_DOUBLE_EQ(servo2.back().volts, b.rig().servo(2).line_volts(1'000'000));
    EXPECT_GT(servo2.back().volts, 1.6); // on its way to +90 deg: 2.0 V
    EXPECT_DOUBLE_EQ(b.traces()[1].analog->samples().back().volts, 1.5);
    EXPECT_DOUBLE_EQ(b.lanes()[2].values.front().min, 1.5); // Y0: servo 0 at 0 deg
    EXPECT_EQ(b.traces()[3].digital, &b.pwm(0, 1));
    // 0.1 s of 20 ms periods, one pulse each: five widths, four periods.
    EXPECT_EQ(b.pwm_stats(0, 1).width.count, 5u);
    EXPECT_EQ(b.pwm_stats(0, 1).period.count, 4u);
    EXPECT_GE(b.pwm_stats(0, 1).period.min, 200'000u); // 20 ms plus Timer1's reload latency (pwm3.c)
    EXPECT_LT(b.pwm_stats(0, 1).period.min, 200'100u);
    EXPECT_FALSE(b.commanding());
}

// On the robot every unit has its own recorders, and "u5.RC1" is unit 5's
// pin; the first unit's move is the slave board's.
TEST(Bench, RobotSignalsAreTheirUnitsNets) {
    ScopeOptions o = parse_options({"--board", "robot", "--trace", "u5.RC1,u2.servo0"});
    o.firmware = FIRMWARE_DIR "/boards_pwm3.so";
    Bench b(o);
    b.run(500'000, {0, 500'000});
    ASSERT_EQ(b.units(), 8);
    EXPECT_EQ(b.traces()[0].digital, &b.pwm(5, 1));
    EXPECT_NE(&b.pwm(5, 1), &b.pwm(4, 1));
    // 50 ms: pulses at the starts of three 20 ms periods, two periods between.
    EXPECT_EQ(b.pwm_stats(7, 2).width.count, 3u);
    EXPECT_EQ(b.pwm_stats(7, 2).period.count, 2u);
    EXPECT_EQ(b.lanes()[1].values.front().min, 1.5);
    EXPECT_TRUE(b.commanding());
    Move m = Bench::move_for(0);
    EXPECT_EQ(m.position_deg, (std::array<int, 3>{30, -45, 20}));
    EXPECT_EQ(m.ticks, 25);
    EXPECT_EQ(Bench::move_for(7).position_deg, (std::array<int, 3>{-26, -3, -22}));
}

// The bench hands its recordings on period by period and drops them; its
// VCD, picture and table are those of recordings kept whole.  The window
// starts and ends inside periods; servo1's line is a wave while it moves.
TEST(Bench, StreamedOutputsAreThoseOfWholeRecordings) {
    ScopeOptions o;
    o.board = "slave-silent";
    o.firmware = FIRMWARE_DIR "/boards_pwm3.so";
    o.signals = {"RC1", "servo1", "AN0", "RB0"};
    Bench b(o);
    pic18::Mcu &m = b.rig().unit(0).mcu();
    pic18::EdgeRecorder rc1(m.pin("RC1"), "RC1"), rb0(m.pin("RB0"), "RB0");
    pic18::AnalogRecorder servo1(b.rig().unit(0).mux().channel(MUX_SERVO(1)), "servo1", Bench::kAnalogPeriod);
    pic18::AnalogRecorder an0(m.an(PIN_MUX_ADC_CHANNEL), "AN0", Bench::kAnalogPeriod);
    constexpr uint64_t kEnd = 3'000'000;
    Window w{450'000, 2'650'000};
    std::ostringstream streamed, whole;
    pic18::VcdStream vcd(streamed, 100'000, b.digital(), b.analog(), w.begin, w.end);
    b.run(kEnd, w, &vcd);
    servo1.finish(kEnd);
    an0.finish(kEnd);
    pic18::write_vcd(whole, 100'000, {&rc1, &rb0}, {&servo1, &an0}, w.begin, w.end);
    std::string file = whole.str();
    EXPECT_EQ(streamed.str(), file);
    EXPECT_GT(std::count(file.begin(), file.end(), '#'), 1000);
    PwmStats s = b.pwm_stats(0, 1), k = pwm_stats(rc1.initial(), rc1.edges());
    EXPECT_EQ(s.width.count, k.width.count);
    EXPECT_EQ(s.period.max, k.period.max);
    EXPECT_DOUBLE_EQ(s.width.mean, k.width.mean);
    std::vector<PlotLane> lanes = b.lanes();
    std::vector<LevelSpan> levels = digital_columns(rc1.initial(), rc1.edges(), w, kPlotColumns);
    std::vector<ValueSpan> values = analog_columns(servo1.samples(), w, kPlotColumns);
    for (int x = 0; x < kPlotColumns; ++x) {
        auto i = static_cast<std::size_t>(x);
        EXPECT_EQ(lanes[0].levels[i].low, levels[i].low) << x;
        EXPECT_EQ(lanes[0].levels[i].high, levels[i].high) << x;
        EXPECT_DOUBLE_EQ(lanes[1].values[i].min, values[i].min) << x;
        EXPECT_DOUBLE_EQ(lanes[1].values[i].max, values[i].max) << x;
    }
}

// 2 s of the board: the recorders keep at most one 20 ms period's changes,
// one pulse (two edges) of a PWM pin and 200 000 / 100 grid samples of an
// analog trace, plus the value held from before.
TEST(Bench, RecordersHoldOnePeriod) {
    ScopeOptions o;
    o.board = "slave-silent";
    o.firmware = FIRMWARE_DIR "/boards_pwm3.so";
    o.signals = {"RC0", "servo0"};
    Bench b(o);
    b.run(20'000'000, {0, 20'000'000});
    EXPECT_EQ(b.pwm_stats(0, 0).width.count, 100u); // 2 s / 20 ms
    EXPECT_LE(b.pwm(0, 0).edges().size(), 2u);
    EXPECT_LE(b.traces()[1].analog->samples().size(), 200'000u / Bench::kAnalogPeriod + 1);
}
