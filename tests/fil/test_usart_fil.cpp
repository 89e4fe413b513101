// The USART driven by real firmware, with a bit-level far end: an echo
// through a pseudo-terminal at 115200 Bd, an overrun, and baud mismatches.
// Frame timing is measured from RC6 edges, in cycles.
#include "fil_support.h"
#include "io/serial_line.h"
#include "io/usart_pty.h"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <termios.h>
#include <unistd.h>

using namespace pic18;
using namespace pic18::test;

// Decision T1, from the datasheet: the instruction in progress (1 Tcy) and
// the 2-cycle forced call to the vector; not the model's own constant.
constexpr uint64_t kDatasheetLatencyTcy = 3;

namespace {

constexpr uint64_t kBit = 88; // SPBRG 21, BRGH 1: 113636 Bd
constexpr uint64_t kFrame = 10 * kBit;
constexpr uint64_t kWindow = 10000; // the runner's lock-step window

// Frame starts on RC6: a falling edge at least one frame after the last start.
// Every edge of a frame must lie a whole number of bits after its start.
std::vector<uint64_t> frame_starts(const EdgeRecorder &tx) {
    std::vector<uint64_t> starts;
    for (const Edge &e : tx.edges()) {
        if (e.cycle < 100)
            continue; // SPEN raising the idle line
        if (!e.level && (starts.empty() || e.cycle >= starts.back() + kFrame))
            starts.push_back(e.cycle);
        else
            EXPECT_EQ((e.cycle - starts.back()) % kBit, 0u) << "edge at " << e.cycle;
    }
    return starts;
}

int open_slave(const std::string &name) {
    int fd = open(name.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK);
    termios t{};
    tcgetattr(fd, &t);
    cfmakeraw(&t);
    tcsetattr(fd, TCSANOW, &t);
    return fd;
}

} // namespace

// The host writes to the pty as a serial program would; the bytes go in at
// the next window boundary and come back through the firmware.
TEST(UsartFirmware, EchoThroughPtyAt115200) {
    Mcu m(config(), firmware("usart_echo"));
    UsartPty pty;
    SerialLine line(m, pty, SerialLineConfig{115200, 8});
    EdgeRecorder tx(m.pin("RC6"), "RC6");
    int host = open_slave(pty.slave_name());
    ASSERT_GE(host, 0);
    const std::string msg = "Hello, PIC18F258!\n";
    ASSERT_EQ(write(host, msg.data(), msg.size()), static_cast<ssize_t>(msg.size()));
    std::string echo;
    uint64_t end = 0;
    while (echo.size() < msg.size() && end < 100 * kWindow) {
        end += kWindow;
        m.run_until(end);
        pty.exchange(line);
        char buf[64];
        for (ssize_t n; (n = read(host, buf, sizeof buf)) > 0;)
            echo.append(buf, static_cast<std::size_t>(n));
    }
    close(host);
    EXPECT_EQ(echo, msg);
    std::vector<uint64_t> starts = frame_starts(tx);
    EXPECT_EQ(starts.size(), msg.size());
    for (std::size_t i = 1; i < starts.size(); ++i)
        EXPECT_GE(starts[i] - starts[i - 1], kFrame);
    // The bytes entered at the first boundary (cycle 10000), one frame of the
    // far end (10 x 86.8 Tcy) each; the echoes keep up but cannot be faster
    // than the MCU's own 880-Tcy frames.
    ASSERT_FALSE(starts.empty());
    EXPECT_GT(starts.front(), kWindow + 842);
    EXPECT_LT(starts.back(), kWindow + msg.size() * kFrame + 2 * kFrame);
    EXPECT_EQ(m.usart().stats().framing_errors, 0u);
    EXPECT_EQ(m.usart().stats().received, msg.size());
    EXPECT_EQ(m.usart().stats().sent, msg.size());
}

// 115200 Bd against 113636 Bd works; 57600 Bd gives framing errors and
// corrupted bytes.
TEST(UsartFirmware, BaudMismatch) {
    for (double baud : {115200.0, 57600.0}) {
        Mcu m(config(), firmware("usart_echo"));
        MemoryStream host;
        SerialLine line(m, host, SerialLineConfig{baud, 8});
        std::vector<uint8_t> sent = {0x00, 0x55, 0xA5, 0xFF, 0x0F, 0x80};
        m.run_until(1000);
        for (uint8_t c : sent)
            line.send(c);
        m.run_until(30000);
        if (baud == 115200.0) {
            EXPECT_EQ(host.bytes(), sent);
            EXPECT_EQ(m.usart().stats().framing_errors, 0u);
        } else {
            EXPECT_NE(host.bytes(), sent);
            EXPECT_GT(m.usart().stats().framing_errors, 0u);
        }
    }
}

TEST(UsartFirmware, ThirdByteOverrunsUntilCrenToggles) {
    Mcu m(config(), firmware("usart_overrun"));
    MemoryStream host;
    SerialLine line(m, host, SerialLineConfig{0, 8}); // exactly the firmware's rate
    EdgeRecorder rc0(m.pin("RC0"), "RC0");
    m.run_until(1000);
    for (uint8_t c : {'1', '2', '3'})
        line.send(c);
    // The third stop bit's last sample: two frames and 9 9/16 bits after 1000.
    uint64_t oerr_at = 1000 + 2 * kFrame + 842;
    m.run_until(oerr_at + 3 * kFrame);
    ASSERT_EQ(rc0.edges().size(), 1u);
    EXPECT_GE(rc0.edges()[0].cycle, oerr_at);
    EXPECT_LT(rc0.edges()[0].cycle, oerr_at + 50) << "one poll iteration after OERR";
    EXPECT_EQ(host.bytes(), (std::vector<uint8_t>{'1', '2'}));
    line.send('4'); // arrives while OERR stops the receiver
    m.run_until(m.now() + 2 * kFrame);
    m.pin("RB0").drive_external(m.now(), true);
    m.run_until(m.now() + 2 * kFrame);
    line.send('5');
    m.run_until(m.now() + 3 * kFrame);
    EXPECT_EQ(host.bytes(), (std::vector<uint8_t>{'1', '2', 'N', '5'}));
    EXPECT_EQ(m.usart().stats().overruns, 1u);
    EXPECT_EQ(m.usart().stats().received, 3u);
}

// A wait loop on a stable SFR whose exit condition already holds must exit
// at once, not be fast-forwarded to the next event: TXIF is set by TXEN, and
// nothing is scheduled for 100 000 Tcy.
TEST(UsartFirmware, WaitForTxifThatIsAlreadySetDoesNotSkip) {
    for (bool spin_ff : {true, false}) {
        Mcu m(config(spin_ff), firmware("usart_tx_ready"));
        EdgeRecorder rc0(m.pin("RC0"), "RC0");
        m.run_until(100000);
        ASSERT_EQ(rc0.edges().size(), 1u);
        EXPECT_LT(rc0.edges()[0].cycle, 100u) << "spin ff " << spin_ff;
    }
}

// RCIF as an interrupt: each stop bit vectors 3 Tcy later, the ISR's RCREG
// read clears the flag, and 40 back-to-back bytes at the firmware's own
// rate all come back without an overrun.
TEST(UsartFirmware, InterruptDrivenEchoKeepsUp) {
    Mcu m(config(), firmware("usart_isr_echo"));
    MemoryStream host;
    SerialLine line(m, host); // exactly the firmware's rate
    std::vector<uint8_t> sent;
    for (unsigned i = 0; i < 40; ++i)
        sent.push_back(static_cast<uint8_t>('A' + i));
    m.run_until(1000);
    for (uint8_t c : sent)
        line.send(c);
    m.run_until(1000 + 42 * kFrame);
    EXPECT_EQ(host.bytes(), sent);
    const IsrStats &high = m.irq().stats(Vector::High);
    EXPECT_EQ(high.count, sent.size());
    EXPECT_EQ(high.worst_latency, kDatasheetLatencyTcy);
    EXPECT_EQ(m.irq().lost(Irq::RC), 0u);
    EXPECT_EQ(m.usart().stats().overruns, 0u);
}
