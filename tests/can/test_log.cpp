// The candump log read back by python-can and converted by can-utils'
// log2asc; each check is skipped where its tool is not installed.
#include "test_node.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>

using namespace can_test;

namespace {

std::string run(const std::string &cmd, int &status) {
    std::string out;
    FILE *p = popen(cmd.c_str(), "r");
    char buf[512];
    while (p && fgets(buf, sizeof buf, p))
        out += buf;
    status = p ? pclose(p) : -1;
    return out;
}

// Three frames (standard, extended, remote) on a 500 kbit/s bus.
std::string write_log(const std::string &path, uint64_t epoch_ns = 0) {
    Bus bus(2000);
    TestNode a, b;
    bus.attach(a);
    bus.attach(b);
    std::ofstream out(path);
    CandumpWriter w(out, "can0", epoch_ns);
    bus.on_frame([&](uint64_t t, const Frame &f) { w.write(t, f); });
    send(bus, 0, a, frame(0x123, {0xDE, 0xAD, 0xBE, 0xEF}), 0);
    send(bus, 0, a, frame(0x1F334455, {1, 2, 3, 4, 5, 6, 7, 8}, true), 0);
    Frame r = frame(0x321, {});
    r.remote = true;
    r.dlc = 2;
    send(bus, 1, b, r, 1500000000); // 1.5 s
    bus.advance_to(2000000000);
    out.close();
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

} // namespace

TEST(CanLog, CandumpLines) {
    std::string log = write_log(::testing::TempDir() + "can_lines.log");
    // 0x123's valid instant: SOF at 2 us, 78 bits -> the 77th bit ends at 156 us.
    EXPECT_EQ(log.substr(0, log.find('\n')), "(0000000000.000156) can0 123#DEADBEEF");
    EXPECT_NE(log.find(" can0 1F334455#0102030405060708\n"), std::string::npos);
    EXPECT_NE(log.find("(0000000001.50"), std::string::npos);
    EXPECT_NE(log.find(" can0 321#R2\n"), std::string::npos);
}

TEST(CanLog, PythonCanReadsIt) {
    std::string path = ::testing::TempDir() + "can_python.log";
    write_log(path);
    int status = 0;
    std::string out;
    bool found = false;
    for (std::string py : {std::string(CAN_PYTHON), std::string("/usr/bin/python3")}) {
        if (py.empty())
            continue;
        out = run(py + " " CAN_TEST_DIR "/check_candump.py " + path, status);
        if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
            found = true;
            break;
        }
    }
    if (!found)
        FAIL() << "python-can is not installed (Debian python3-can; scripts/install-deps installs it)";
    std::istringstream lines(out);
    std::string l1, l2, l3;
    std::getline(lines, l1);
    std::getline(lines, l2);
    std::getline(lines, l3);
    EXPECT_EQ(l1, "0.000156 123 0 0 4 DEADBEEF");
    EXPECT_EQ(l2.substr(l2.find(' ')), " 1F334455 1 0 8 0102030405060708");
    EXPECT_EQ(l3.substr(l3.find(' ')), " 321 0 1 2 ");
}

TEST(CanLog, Log2ascConvertsIt) {
    int status = 0;
    run("command -v log2asc >/dev/null 2>&1", status);
    if (status != 0)
        FAIL() << "log2asc is not installed (Debian can-utils; scripts/install-deps installs it)";
    std::string path = ::testing::TempDir() + "can_asc.log", asc = ::testing::TempDir() + "can_asc.asc";
    write_log(path, 1000000000); // see CandumpWriter on log2asc and times under 1 s
    run("log2asc -I " + path + " -O " + asc + " can0", status);
    ASSERT_EQ(status, 0);
    std::ifstream in(asc);
    std::stringstream s;
    s << in.rdbuf();
    std::string text = s.str();
    EXPECT_NE(text.find("   0.000000 1  123             Rx   d 4 DE AD BE EF"), std::string::npos) << text;
    EXPECT_NE(text.find("1F334455x       Rx   d 8 01 02 03 04 05 06 07 08"), std::string::npos) << text;
    EXPECT_NE(text.find("321             Rx   r 2"), std::string::npos) << text;
    EXPECT_EQ(text.find("date", 1), std::string::npos) << text; // one header
}
