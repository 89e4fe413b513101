#include "io/vcd.h"
#include "io/vcd_stream.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using pic18::VcdWriter;

constexpr uint64_t k100ns = 100000;

const char *const kTinyFile = "$version pic18sim $end\n"
                              "$timescale 100 ns $end\n"
                              "$scope module pic18sim $end\n"
                              "$var wire 1 ! mcu0_RC0 $end\n"
                              "$var wire 1 \" mcu0_RC1 $end\n"
                              "$var real 64 # pot $end\n"
                              "$upscope $end\n"
                              "$enddefinitions $end\n"
                              "#0\n"
                              "$dumpvars\n"
                              "0!\n"
                              "1\"\n"
                              "r1.25 #\n"
                              "$end\n"
                              "#3\n"
                              "1!\n"
                              "#4\n"
                              "r2.5 #\n"
                              "x\"\n"
                              "#9\n";

// The calls that kTinyFile records, including ones that must leave no trace.
void write_tiny(std::ostream &out) {
    VcdWriter w(out, k100ns);
    int rc0 = w.add_wire("mcu0.RC0", 0);
    int rc1 = w.add_wire("mcu0.RC1");
    int pot = w.add_real("pot", 0.0);
    w.change(0, rc1, 1); // time 0: shown by $dumpvars
    w.change_real(0, pot, 1.25);
    w.change(2, rc0, 0); // same value: nothing at #2
    w.change(3, rc0, 1);
    w.change_real(4, pot, 2.5);
    w.change(4, rc1, VcdWriter::X);
    w.change(6, rc0, 0); // back to 1 at the same time: last wins, nothing at #6
    w.change(6, rc0, 1);
    w.finish(9);
}

TEST(Vcd, TinyFileExactText) {
    std::ostringstream out;
    write_tiny(out);
    EXPECT_EQ(out.str(), kTinyFile);
}

TEST(Vcd, SameCallsGiveSameBytes) {
    std::ostringstream a, b;
    write_tiny(a);
    write_tiny(b);
    EXPECT_EQ(a.str(), b.str());
}

TEST(Vcd, DestructorFinishesAtLastChange) {
    std::ostringstream out;
    {
        VcdWriter w(out, k100ns);
        int a = w.add_wire("a", 0);
        w.change(7, a, 1);
    }
    EXPECT_NE(out.str().find("#7\n1!\n"), std::string::npos) << out.str();
}

TEST(Vcd, TimeMustNotDecrease) {
    std::ostringstream out;
    VcdWriter w(out, k100ns);
    int a = w.add_wire("a", 0);
    w.change(10, a, 1);
    w.change(10, a, 0); // equal time is fine
    EXPECT_THROW(w.change(9, a, 1), std::logic_error);
    EXPECT_THROW(w.finish(9), std::logic_error);
    w.finish(10);
}

TEST(Vcd, UsageErrors) {
    std::ostringstream out;
    VcdWriter w(out, k100ns);
    int a = w.add_wire("a", 0);
    int r = w.add_real("r", 0.0);
    EXPECT_THROW(w.add_wire("b", 2), std::invalid_argument);
    EXPECT_THROW(w.change(0, a, 5), std::invalid_argument);
    EXPECT_THROW(w.change_real(0, a, 1.0), std::invalid_argument);
    EXPECT_THROW(w.change(0, r, 1), std::invalid_argument);
    EXPECT_THROW(w.change(0, 99, 1), std::out_of_range);
    w.change(1, a, 1);
    EXPECT_THROW(w.add_wire("late", 0), std::logic_error);
    w.finish(2);
    EXPECT_THROW(w.change(3, a, 0), std::logic_error);
}

std::string timescale_line(uint64_t ps) {
    std::ostringstream out;
    VcdWriter w(out, ps);
    w.finish(0);
    std::string text = out.str();
    auto begin = text.find("$timescale");
    return text.substr(begin, text.find('\n', begin) - begin);
}

TEST(Vcd, LegalTimescales) {
    EXPECT_EQ(timescale_line(1), "$timescale 1 ps $end");
    EXPECT_EQ(timescale_line(10), "$timescale 10 ps $end");
    EXPECT_EQ(timescale_line(1000), "$timescale 1 ns $end");
    EXPECT_EQ(timescale_line(100000), "$timescale 100 ns $end");
    EXPECT_EQ(timescale_line(1000000), "$timescale 1 us $end");
    EXPECT_EQ(timescale_line(10000000000), "$timescale 10 ms $end");
    EXPECT_EQ(timescale_line(100000000000000), "$timescale 100 s $end");
}

TEST(Vcd, IllegalTimescalesThrow) {
    std::ostringstream out;
    for (uint64_t ps : {0ull, 2ull, 20ull, 50000ull, 1001ull, 1000000000000000ull})
        EXPECT_THROW(VcdWriter(out, ps), std::invalid_argument) << ps;
}

// id -> name of every $var line.
std::map<std::string, std::string> declared(const std::string &text) {
    std::map<std::string, std::string> vars;
    std::istringstream in(text);
    std::string word, type, size, id, name;
    while (in >> word) {
        if (word == "$var" && in >> type >> size >> id >> name)
            vars[id] = name;
    }
    return vars;
}

TEST(Vcd, IdentifierCodesForManyVariables) {
    std::ostringstream out;
    VcdWriter w(out, k100ns);
    const int count = 1000;
    for (int i = 0; i < count; ++i)
        w.add_wire("w" + std::to_string(i), 0);
    w.finish(0);
    auto vars = declared(out.str());
    ASSERT_EQ(vars.size(), static_cast<size_t>(count)); // all codes distinct
    std::set<size_t> lengths;
    for (const auto &[id, name] : vars) {
        for (char c : id)
            EXPECT_TRUE(c >= 33 && c <= 126) << name;
        lengths.insert(id.size());
    }
    EXPECT_EQ(lengths, (std::set<size_t>{1, 2}));
    EXPECT_EQ(vars["~"], "w93");
    EXPECT_EQ(vars["!!"], "w94");
}

TEST(Vcd, NamesAreSanitisedFlat) {
    std::ostringstream out;
    VcdWriter w(out, k100ns);
    for (const char *name : {"mcu0.RC0", "9lives", "", "a b-c[3]", "_ok.Z9"})
        w.add_wire(name, 0);
    EXPECT_THROW(w.add_wire("mcu0_RC0", 0), std::invalid_argument); // same as mcu0.RC0
    w.finish(0);
    std::set<std::string> names;
    for (const auto &[id, name] : declared(out.str()))
        names.insert(name);
    EXPECT_EQ(names, (std::set<std::string>{"mcu0_RC0", "_9lives", "_", "a_b_c_3_", "_ok_Z9"}));
}

// --- Reading the file back with the viewers' own parsers, where they are installed. ---

bool have(const char *tool) {
    return std::system(("command -v " + std::string(tool) + " >/dev/null 2>&1").c_str()) == 0;
}

std::string run(const std::string &command) {
    std::string output;
    FILE *pipe = popen(command.c_str(), "r");
    if (pipe == nullptr)
        return output;
    char buf[4096];
    while (size_t n = fread(buf, 1, sizeof buf, pipe))
        output.append(buf, n);
    EXPECT_EQ(pclose(pipe), 0) << command;
    return output;
}

// "time name value" for every change after $enddefinitions, sorted: the order of the changes
// within one time and the identifier codes are the writer's choice, the content is not.
std::vector<std::string> changes(const std::string &text) {
    auto names = declared(text);
    std::istringstream in(text.substr(text.find("$enddefinitions")));
    std::vector<std::string> out;
    std::string word, time = "?";
    in >> word >> word; // "$enddefinitions $end"
    while (in >> word) {
        if (word[0] == '#')
            time = word.substr(1);
        else if (std::string id; word[0] == 'r' && in >> id) // "r<value> <code>"
            out.push_back(time + " " + names[id] + " " + word);
        else if (word[0] != '$')
            out.push_back(time + " " + names[word.substr(1)] + " " + word[0]);
    }
    std::sort(out.begin(), out.end());
    return out;
}

class VcdFile : public ::testing::Test {
protected:
    std::filesystem::path dir = std::filesystem::temp_directory_path() / ("test_vcd_" + std::to_string(::getpid()));
    std::filesystem::path vcd = dir / "tiny.vcd";

    void SetUp() override {
        std::filesystem::create_directories(dir);
        std::ofstream out(vcd);
        write_tiny(out);
    }
    void TearDown() override { std::filesystem::remove_all(dir); }
};

// vcd2fst exits 0 even on garbage, so convert there and back and compare the changes.
TEST_F(VcdFile, GtkwaveReadsItBack) {
    if (!have("vcd2fst") || !have("fst2vcd"))
        FAIL() << "gtkwave's vcd2fst/fst2vcd not installed (Debian gtkwave; scripts/install-deps installs it)";
    auto fst = dir / "tiny.fst";
    run("vcd2fst " + vcd.string() + " " + fst.string() + " 2>&1");
    std::string back = run("fst2vcd " + fst.string());
    EXPECT_EQ(changes(back), changes(kTinyFile)) << back;
}

TEST_F(VcdFile, SigrokReadsTheWires) {
    if (!have("sigrok-cli"))
        FAIL() << "sigrok-cli not installed (Debian sigrok-cli; scripts/install-deps installs it)";
    std::string bits = run("sigrok-cli -i " + vcd.string() + " -O bits 2>&1");
    // One sample per 100 ns from #0 to #9, eight to a group; x reads as 0; no real channel.
    EXPECT_NE(bits.find("mcu0_RC0:00011111 1\n"), std::string::npos) << bits;
    EXPECT_NE(bits.find("mcu0_RC1:11110000 0\n"), std::string::npos) << bits;
    EXPECT_EQ(bits.find("pot"), std::string::npos) << bits;
}

// --- VcdStream: the file written window by window from recorders that drop what it took. ---

// A streambuf that only counts: the file of a long run without keeping it.
class CountingBuf : public std::streambuf {
public:
    std::size_t bytes = 0;

protected:
    int_type overflow(int_type c) override {
        bytes += traits_type::eq_int_type(c, traits_type::eof()) ? 0 : 1;
        return traits_type::not_eof(c);
    }
    std::streamsize xsputn(const char *, std::streamsize n) override {
        bytes += static_cast<std::size_t>(n);
        return n;
    }
};

// Two MCUs' pins and an analog net, recorded twice: once streamed and
// discarded window by window, once whole.  Inside each 100-cycle window
// the second pin's edges come first (its MCU ran first), so the changes
// arrive out of time order; there are edges on the boundaries (one recorded
// before the window it belongs to) and two at
// one cycle, and a wave sampled on the grid across each boundary.
struct TwoRecordings {
    pic18::Pin a{"RC0"}, b{"RC1"};
    pic18::AnalogNet net{"pot"};
    pic18::EdgeRecorder ra{a, "mcu0.RC0"}, rb{b, "mcu1.RC0"};
    pic18::AnalogRecorder rn{net, "pot", 10};
    pic18::EdgeRecorder wa{a, "mcu0.RC0"}, wb{b, "mcu1.RC0"};
    pic18::AnalogRecorder wn{net, "pot", 10};

    void window(uint64_t k) {
        uint64_t t = 100 * k;
        b.drive_external(t + 50, true);
        b.drive_external(t + 100, false); // on the boundary: kept for the next window
        a.drive_external(t, k % 2 == 0);
        a.drive_external(t + 10, true);
        a.drive_external(t + 10, false);
        net.drive(t + 30, static_cast<double>(k % 3), 100);
        net.drive(
            t + 70, [](uint64_t c) { return static_cast<double>(c) / 1000; }, 100);
    }

    // The streamed file of windows 0..9 (the run ends at cycle 1000).
    std::string streamed(uint64_t begin, uint64_t end) {
        std::ostringstream out;
        pic18::VcdStream vcd(out, k100ns, {&ra, &rb}, {&rn}, begin, end);
        for (uint64_t k = 0; k < 10; ++k) {
            window(k);
            uint64_t boundary = 100 * (k + 1);
            rn.sample_before(boundary);
            vcd.write_before(boundary);
            ra.discard_before(boundary);
            rb.discard_before(boundary);
            rn.discard_before(boundary);
        }
        rn.finish(1000);
        vcd.finish(1000);
        return out.str();
    }

    std::string whole(uint64_t begin, uint64_t end) {
        wn.finish(1000);
        std::ostringstream out;
        pic18::write_vcd(out, k100ns, {&wa, &wb}, {&wn}, begin, std::min<uint64_t>(end, 1000));
        return out.str();
    }
};

TEST(VcdStream, StreamedFileIsTheWholeRecordingsFile) {
    TwoRecordings r;
    std::string streamed = r.streamed(0, pic18::VcdStream::kNoEnd);
    EXPECT_EQ(streamed, r.whole(0, 1000));
    EXPECT_NE(streamed.find("#50\n1\"\n"), std::string::npos) << streamed; // mcu1's edge, come first
    EXPECT_TRUE(r.ra.edges().empty());
    EXPECT_EQ(r.wa.edges().size(), 10u * 2); // per window: a rise (at its start or +10) and a fall at +10
}

TEST(VcdStream, StreamedWindowIsTheWholeRecordingsWindow) {
    TwoRecordings r;
    std::string streamed = r.streamed(250, 730);
    EXPECT_EQ(streamed, r.whole(250, 730));
    EXPECT_NE(streamed.find("$enddefinitions $end\n#250\n$dumpvars\n"), std::string::npos) << streamed;
    EXPECT_NE(streamed.find("\n#730\n"), std::string::npos);
    EXPECT_EQ(streamed.find("\n#740\n"), std::string::npos);
}

// A pin toggling every 7 cycles for 10^6 cycles in windows of 1000: the
// recorder never holds more than one window's edges, ceil(1000 / 7) = 143,
// while the file grows as the run goes.
TEST(VcdStream, ARecorderHoldsOneWindowHoweverLongTheRun) {
    constexpr uint64_t kWindow = 1000, kHalf = 7, kRun = 1000000;
    pic18::Pin pin("RC0");
    pic18::EdgeRecorder r(pin, "RC0");
    CountingBuf buf;
    std::ostream out(&buf);
    pic18::VcdStream vcd(out, k100ns, {&r}, {});
    std::size_t peak = 0, total = 0, after_first = 0;
    bool level = false;
    uint64_t next = kHalf;
    for (uint64_t end = kWindow; end <= kRun; end += kWindow) {
        for (; next < end; next += kHalf)
            pin.drive_external(next, level = !level);
        peak = std::max(peak, r.edges().size());
        total += r.edges().size();
        vcd.write_before(end);
        r.discard_before(end);
        after_first = after_first ? after_first : buf.bytes;
    }
    vcd.finish(kRun);
    EXPECT_EQ(total, (kRun - 1) / kHalf);
    EXPECT_LE(peak, 143u);
    EXPECT_GT(after_first, 0u);
    EXPECT_GT(buf.bytes, total * std::string("#7\n1!\n").size());
}

// The lock-step windows rule out an edge before a cut; one is an error at the next cut.
TEST(VcdStream, AnEdgeBeforeTheCutIsAnError) {
    pic18::Pin pin("RC0");
    pic18::EdgeRecorder r(pin, "RC0");
    pin.drive_external(5, true);
    r.discard_before(10);
    EXPECT_TRUE(r.edges().empty());
    pin.drive_external(8, false);
    try {
        r.discard_before(20);
        FAIL() << "no error";
    } catch (const std::logic_error &e) {
        EXPECT_EQ(std::string(e.what()),
                  "RC0: an edge at cycle 8 was recorded after the recording was cut at cycle 10");
    }
}

// Discarding keeps the value held at the cut as the first sample.
TEST(VcdStream, AnalogDiscardKeepsTheHeldValue) {
    pic18::AnalogNet net("x");
    net.drive(0, 1.0, 100);
    pic18::AnalogRecorder a(net, "x", 10);
    net.drive(5, 2.0, 100);
    net.drive(15, 3.0, 100);
    a.discard_before(12);
    ASSERT_EQ(a.samples().size(), 2u);
    EXPECT_EQ(a.samples()[0].cycle, 5u);
    EXPECT_DOUBLE_EQ(a.samples()[0].volts, 2.0);
    EXPECT_EQ(a.samples()[1].cycle, 15u);
    a.discard_before(30);
    ASSERT_EQ(a.samples().size(), 1u);
    EXPECT_DOUBLE_EQ(a.samples()[0].volts, 3.0);
    net.drive(20, 4.0, 100);
    EXPECT_THROW(a.discard_before(40), std::logic_error);
}

TEST(VcdStream, EmptyWindowIsRefusedBeforeAnythingIsWritten) {
    std::ostringstream out;
    EXPECT_THROW(pic18::VcdStream(out, k100ns, {}, {}, 10, 10), std::invalid_argument);
    EXPECT_EQ(out.str(), "");
}

} // namespace
