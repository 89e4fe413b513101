#!/usr/bin/env python3
"""End-to-end checks of the LCM telemetry (docs/telemetry.md) on
udpm://239.255.76.67:7667?ttl=0 in a private network namespace: the script
re-runs itself under `unshare -n` and gives that namespace's loopback the
multicast route LCM needs, so nothing leaves the machine and no other LCM
user is heard.  Without the namespace or the route the check fails (a
missing tool in CI is a failure, not a skip).

Checks:
  log          lcm-logger records a phua-sim run, the generated Python types
               decode it, the figures agree with the run's --json summary
               and with a C++ subscriber (lcm_listen) on the same URL
  same         phua-sim, pic18sim and the scope write the same outputs
               (summary, VCD, candump) with and without --lcm, byte for byte,
               while a stopped lcm-logger (SIGSTOP) is subscribed
  commands     a paced phua-sim takes pause, foot, fault, bad commands and
               resume on PHUA_COMMAND and answers each on PHUA_REPLY
  runner       pic18sim's per-MCU messages against its --json summary
  runner_commands  pic18sim on PIC18_COMMAND: pause, resume, and what a
               run without a leg or with one node refuses
  scope        the scope's unit and bus messages against its own table,
               sensor-packet and true-angle lines
  noroute      without the multicast route LCM cannot start: exit 1 and a
               last stderr line that says so, no run

Every figure asserted is in simulated cycles; wall time only bounds waits.
Usage: lcm_check.py CHECK BUILD_DIR PYTHONPATH_OF_TYPES"""
import json
import os
import signal
import subprocess
import sys
import tempfile
import time

URL = "udpm://239.255.76.67:7667?ttl=0"
TCY_S = 100e-9  # 40 MHz: Tcy = 100 ns
TCY_PER_MS = 10_000
MS = 10_000  # Tcy per ms
PERIOD = 20 * MS  # the slave's PWM period, 200 000 Tcy
HOME_WIDTH = 15_000  # slave-firmware.md F4: 1.5 ms at 0 deg


def fail(msg):
    print("FAIL: " + msg)
    sys.exit(1)


def in_private_netns():
    """Re-runs this script in a new network namespace with lo up and the
    multicast route (ecosystem: the route is what multicast on lo needs)."""
    if os.environ.get("LCM_CHECK_NETNS") == "1":
        for cmd in (["ip", "link", "set", "lo", "up"], ["ip", "route", "add", "224.0.0.0/4", "dev", "lo"]):
            r = subprocess.run(cmd, capture_output=True, text=True)
            if r.returncode != 0:
                fail(f"{' '.join(cmd)} in the private namespace: {r.stderr.strip()}")
        return
    env = dict(os.environ, LCM_CHECK_NETNS="1")
    r = subprocess.run([*unshare(), sys.executable, *sys.argv], env=env, timeout=280)
    sys.exit(r.returncode)


def unshare():
    """`unshare -n` as root; `unshare -rn` (a user namespace mapping us to
    root) where root may not, as in a container without CAP_SYS_ADMIN."""
    for cmd in (["unshare", "-n"], ["unshare", "-rn"]):
        try:
            if subprocess.run([*cmd, "true"], capture_output=True).returncode == 0:
                return cmd
        except FileNotFoundError:
            fail("unshare (util-linux) is missing: the LCM checks need a private network namespace")
    fail("cannot make a private network namespace (unshare -n, unshare -rn): the LCM checks need one")


def run_ok(cmd, **kw):
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=240, **kw)
    if r.returncode != 0:
        fail(f"{' '.join(cmd)}: exit {r.returncode}: {r.stderr.strip()}")
    return r


class Background:
    """A helper process (lcm-logger, lcm_listen) that runs while the
    simulation does and is stopped with SIGTERM afterwards."""

    def __init__(self, cmd, ready_line=None):
        self.p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        if ready_line:
            line = self.p.stderr.readline()
            if ready_line not in line:
                fail(f"{cmd[0]} did not start: {line.strip()}")
        elif cmd[0] == "lcm-logger":
            wait_logging(cmd[-1])  # it says nothing when it has joined the group
        if self.p.poll() is not None:
            fail(f"{cmd[0]} exited at once: {self.p.stderr.read().strip()}")

    def stop(self):
        time.sleep(0.3)  # the last datagrams on loopback
        self.p.send_signal(signal.SIGTERM)
        out, err = self.p.communicate(timeout=30)
        return out


def wait_logging(path, seconds=10):
    """Until lcm-logger writes what it hears: a probe on a channel of its own
    (read_log takes PHUA_ channels only), every 50 ms."""
    import lcm
    lc = lcm.LCM(URL)
    end = time.monotonic() + seconds
    while not (os.path.exists(path) and os.path.getsize(path) > 0):
        if time.monotonic() > end:
            fail(f"lcm-logger wrote nothing to {path} within {seconds} s")
        lc.publish("PROBE", b"\0")
        time.sleep(0.05)


def read_log(path):
    import lcm
    import phua

    types = {"STATE": None, "BUS": phua.bus_state_t, "MASTER": phua.master_state_t}
    by_channel = {}
    for e in lcm.EventLog(path, "r"):
        if not e.channel.startswith("PHUA_"):
            continue  # LCM_SELF_TEST
        kind = e.channel.split("_")[1]
        t = phua.unit_state_t if kind.startswith("SCU") else types[kind]
        by_channel.setdefault(e.channel, []).append(t.decode(e.data))
    return by_channel


def udp_retries(run, expected, tries=3):
    """run() -> (result, counts): counts, the messages per channel that each
    receiver (the log, a subscriber) got.  UDP drops the datagrams a receiver
    cannot take while the host deschedules it, and the simulation never
    waits.  Receivers that hold no more than `expected` on every channel and
    fewer on some lost datagrams: the run, deterministic, is made again, at
    most `tries` times.  Any other shortfall goes to the checks at once."""
    for attempt in range(1, tries + 1):
        result, counts = run()
        missing = sum(max(0, want - c.get(ch, 0)) for c in counts for ch, want in expected.items())
        over = any(c.get(ch, 0) > want for c in counts for ch, want in expected.items())
        if missing == 0 or over or attempt == tries:
            return result
        print(f"attempt {attempt}: {missing} datagrams lost by UDP; again")


def check_stamps(msgs, cycles):
    for m in msgs:
        if not 0 < m.cycle <= cycles or abs(m.sim_time_s - m.cycle * TCY_S) > 1e-12:
            fail(f"message at cycle {m.cycle}, {m.sim_time_s} s (run {cycles} cycles)")


def check_unit(u, msgs, j):
    """A unit pulsing at home from the start (phua_check figures): rises at
    0, 20, ..., 980 ms; the meters take an edge at the first 1 ms boundary
    after it.  Messages: at 20 ms (20 ms without a new period: the rise at
    20 ms is not yet taken), after each of the 49 periods (20.1 ms ...
    980.1 ms), and at the end: 1 + 49 + 1 = 51."""
    if len(msgs) != 51:
        fail(f"scu{u}: {len(msgs)} messages, wanted 51")
    last, ju, mcu = msgs[-1], j["units"][u], j["mcus"][u + 1]
    for s in range(3):
        js = ju["servos"][s]
        if last.pwm_periods[s] != js["period"]["count"] or last.pwm_period_cycles[s] != PERIOD:
            fail(f"scu{u} servo{s}: {last.pwm_periods[s]} periods, last {last.pwm_period_cycles[s]}; summary {js}")
        if last.pwm_width_cycles[s] != HOME_WIDTH or js["width"]["max_cycles"] != HOME_WIDTH:
            fail(f"scu{u} servo{s}: width {last.pwm_width_cycles[s]}, summary {js['width']}")
    can = ju["can"]
    if (last.mcu.can_state, last.mcu.can_tec, last.mcu.can_rec) != (can["state"], can["tec"], can["rec"]):
        fail(f"scu{u}: CAN {last.mcu.can_state} {last.mcu.can_tec} {last.mcu.can_rec}, summary {can}")
    if (last.sensor0_packets, last.calibrated, last.deadline_error) != (
            ju["sensor0_packets"], ju["calibrated"], ju["deadline_error"]):
        fail(f"scu{u}: sensor packets {last.sensor0_packets}, summary {ju}")
    high = mcu["isr"]["high"]["max_cycles"]
    # The interval peaks' maximum is the run's maximum; the lost ones add up.
    if max(m.mcu.isr_max_cycles[0] for m in msgs) != high or last.mcu.isr_max_cycles_run[0] != high:
        fail(f"scu{u}: ISR peaks {[m.mcu.isr_max_cycles[0] for m in msgs]}, summary max {high}")
    if sum(m.mcu.lost_interrupts for m in msgs) != sum(mcu["lost_interrupts"].values()):
        fail(f"scu{u}: lost interrupts do not add up to the summary's {mcu['lost_interrupts']}")
    check_foot(u, last)


def check_foot(u, last):
    """scu 0 and 2 read the feet the body stands on (plant/body.toml, W1),
    upright: 3.3 kg g / 8 = 4.0452 N a sensor, the centre of pressure the
    sensors' mean, (-0.375, -0.25) mm (LegSpec); the other units read none."""
    if u not in (0, 2):
        if last.has_foot or last.cop_valid or any(last.foot_newtons):
            fail(f"scu{u}: reads a foot: {list(last.foot_newtons)}")
        return
    if not last.has_foot or any(abs(f - 3.3 * 9.80665 / 8) > 1e-6 for f in last.foot_newtons) or \
            not last.cop_valid or abs(last.cop_mm[0] + 0.375) > 1e-6 or abs(last.cop_mm[1] + 0.25) > 1e-6:
        fail(f"scu{u}: foot {list(last.foot_newtons)} N, CoP {list(last.cop_mm)} (valid {last.cop_valid})")


def check_bus_and_master(by, j):
    """Bus and master every 20 ms: 50 messages in 1 s, the last at the end."""
    bus, master = by["PHUA_BUS_STATE"], by["PHUA_MASTER_STATE"]
    if len(bus) != 50 or len(master) != 50 or bus[-1].cycle != j["cycles"]:
        fail(f"{len(bus)} bus and {len(master)} master messages, wanted 50 each")
    frames = j["can_bus"]["frames"]
    if bus[-1].frames != frames or sum(b.frames_since for b in bus) != frames or frames == 0:
        fail(f"bus frames {bus[-1].frames} (sum {sum(b.frames_since for b in bus)}), summary {frames}")
    errors = sum(m["can"]["errors"] for m in [j["master"]] + j["units"])
    if bus[-1].errors != errors or not all(0 <= b.load_since <= 1 for b in bus):
        fail(f"bus errors {bus[-1].errors}, summary {errors}; loads {[b.load_since for b in bus]}")
    usart, last = j["master"]["usart"], master[-1]
    if (last.usart_sent, last.usart_received, last.mcu.name) != (usart["sent"], usart["received"], "master"):
        fail(f"master usart {last.usart_sent}/{last.usart_received}, summary {usart}")


# A babbling unit 0 (node 1) for 1 ms gives the bus frames to count.
BABBLE = ["--can-fault", "babble:node=1:id=0x123:from=100ms:to=101ms"]


def check_log(build):
    sim, listen = f"{build}/bin/phua-sim", f"{build}/tests/lcm/lcm_listen"

    def run():
        with tempfile.TemporaryDirectory() as d:
            log = os.path.join(d, "run.lcmlog")
            logger = Background(["lcm-logger", "-q", f"--lcm-url={URL}", log])
            listener = Background([listen, URL], ready_line="ready")
            # Paced: 508 datagrams in a burst can overrun a loaded machine's
            # socket buffers.
            j = json.loads(run_ok([sim, "--pace", "1", "--seconds", "1", "--json", "--lcm", URL, *BABBLE]).stdout)
            heard = json.loads(listener.stop())
            logger.stop()
            by = read_log(log)
        return (j, heard, by), [{ch: len(m) for ch, m in by.items()}, heard["channels"]]

    # check_unit, check_bus_and_master: 51 per unit, 50 bus and master.
    expected = {f"PHUA_SCU{u}_STATE": 51 for u in range(8)} | {"PHUA_BUS_STATE": 50, "PHUA_MASTER_STATE": 50}
    j, heard, by = udp_retries(run, expected)
    for ch, msgs in by.items():
        check_stamps(msgs, j["cycles"])
    for u in range(8):
        check_unit(u, by.get(f"PHUA_SCU{u}_STATE", []), j)
    check_bus_and_master(by, j)
    counts = {ch: len(m) for ch, m in by.items()}
    if heard["channels"] != counts:
        fail(f"the C++ subscriber heard {heard['channels']}, the log holds {counts}")
    for u, seen in heard["units"].items():
        last = by[f"PHUA_SCU{u}_STATE"][-1]
        if seen["cycle"] != last.cycle or seen["pwm_periods"] != list(last.pwm_periods):
            fail(f"scu{u}: the C++ subscriber's last message {seen}, the log's at {last.cycle}")
    if heard["bus"]["frames"] != j["can_bus"]["frames"]:
        fail(f"the C++ subscriber's bus {heard['bus']}, summary {j['can_bus']}")
    print(f"ok: {sum(counts.values())} messages logged and heard; 8 units x 51, bus and master x 50, "
          f"{j['can_bus']['frames']} frames; figures as the summary's")


def files_of(d, names):
    out = {}
    for n in names:
        with open(os.path.join(d, n), "rb") as f:
            out[n] = f.read()
    return out


def strip_wall(app, stdout):
    """The summary without the figures that are wall time (and the pty's name)."""
    if app == "scope":
        return [l for l in stdout.splitlines() if not l.startswith("wall time")]
    j = json.loads(stdout)
    for k in ("wall_seconds", "real_time_factor", "cycles_per_second"):
        j.pop(k, None)
    if "master" in j:
        j["master"]["pty"].pop("path")
    return j


def outputs(app, cmd, d, names, lcm):
    extra = ["--lcm", URL] if lcm else []
    r = run_ok(cmd + extra, cwd=d)
    return strip_wall(app, r.stdout), files_of(d, names)


def check_same(build):
    fw = f"{build}/firmware/slave.so"
    runs = {
        "phua-sim": ([f"{build}/bin/phua-sim", "--pace", "0", "--seconds", "0.5", "--json", "--vcd", "t.vcd",
                      "--trace", "scu0.RC0,scu3.RC1", "--can-log", "can.log", *BABBLE], ["t.vcd", "can.log"]),
        "pic18sim": ([f"{build}/bin/pic18sim", fw, fw, "--seconds", "0.2", "--json", "--can-bitrate", "1000000",
                      "--can-fault", "babble:node=0:id=0x123:from=10ms:to=11ms", "--can-log", "can.log", "--vcd",
                      "t.vcd", "--trace", "RC0"], ["t.vcd", "can.log"]),
        "scope": ([f"{build}/bin/scope", "--board", "robot", "--seconds", "3", "--vcd", "t.vcd", "--trace",
                   "u0.RC0,u5.RC2"], ["t.vcd"]),
    }
    with tempfile.TemporaryDirectory() as logs:
        logger = Background(["lcm-logger", "-q", "--lcm-url=" + URL, os.path.join(logs, "run.lcmlog")])
        logger.p.send_signal(signal.SIGSTOP)  # a subscriber that takes nothing must not hold a run up
        for app, (cmd, names) in runs.items():
            with tempfile.TemporaryDirectory() as a, tempfile.TemporaryDirectory() as b:
                plain, with_lcm = outputs(app, cmd, a, names, False), outputs(app, cmd, b, names, True)
            if plain != with_lcm:
                fail(f"{app}: the outputs differ with --lcm")
            if app != "scope" and b"#" not in with_lcm[1]["can.log"]:
                fail(f"{app}: the candump log has no frames to compare")
        logger.p.send_signal(signal.SIGCONT)
        logger.stop()
    print("ok: phua-sim, pic18sim and scope: summary, VCD and candump the same with --lcm")


class Client:
    """The test's side of the command channel, with the generated types."""

    def __init__(self, prefix="PHUA"):
        import lcm
        import phua
        self.phua, self.prefix = phua, prefix
        self.lc = lcm.LCM(URL)
        self.replies, self.units, self.buses, self.mcus = {}, [], [], []
        self.lc.subscribe(prefix + "_REPLY", lambda ch, d: self.on_reply(d))
        self.lc.subscribe("PIC18_MCU0_STATE", lambda ch, d: self.mcus.append(phua.mcu_state_t.decode(d)))
        self.lc.subscribe("PHUA_SCU0_STATE", lambda ch, d: self.units.append(phua.unit_state_t.decode(d)))
        self.lc.subscribe("PHUA_BUS_STATE", lambda ch, d: self.buses.append(phua.bus_state_t.decode(d)))

    def on_reply(self, data):
        r = self.phua.reply_t.decode(data)
        self.replies[r.seq] = r

    def pump(self, seconds):
        end = time.monotonic() + seconds
        while time.monotonic() < end:
            self.lc.handle_timeout(50)

    def wait(self, what, pred, seconds=20):
        end = time.monotonic() + seconds
        while not pred():
            if time.monotonic() > end:
                fail(f"no {what} within {seconds} s")
            self.lc.handle_timeout(50)

    def send(self, seq, text):
        c = self.phua.command_t()
        c.seq, c.text = seq, text
        self.lc.publish(self.prefix + "_COMMAND", c.encode())
        self.wait(f"reply to '{text}'", lambda: seq in self.replies)
        return self.replies[seq]


def expect(r, ok, message):
    if r.ok != ok or r.message != message:
        fail(f"'{r.command}': ok {r.ok}, '{r.message}'; wanted ok {ok}, '{message}'")


def check_commands(build):
    sim = subprocess.Popen([f"{build}/bin/phua-sim", "--pace", "1", "--json", "--lcm", URL],
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        c = Client()
        c.wait("unit message", lambda: c.units)
        paused = c.send(1, "pause")
        expect(paused, True, "paused")
        c.pump(0.5)
        if max(u.cycle for u in c.units) > paused.cycle:
            fail(f"a message after the pause at cycle {paused.cycle}")
        # Paused, every command acts at the boundary the pause stopped at.
        push = c.send(2, "push 2 0")
        expect(push, True, "pushed 2 0 N")
        expect(c.send(3, "frobnicate"), False,
               "unknown command 'frobnicate' (expected pause, resume, foot, push or fault)")
        expect(c.send(4, "foot 3 1 1 1 1"), False, "foot: phua-sim's feet carry the body; push FX FY moves their load")
        expect(c.send(5, "fault babble:node=4:id=0x7FF:to=1ms"), True, "fault added")
        c.lc.publish("PHUA_COMMAND", b"\x01\x02\x03")
        c.wait("reply to bytes that are no command_t", lambda: -1 in c.replies)
        expect(c.replies[-1], False, "not a phua.command_t (its fingerprint or size is wrong)")
        expect(c.send(6, "resume"), True, "resumed")
        if {r.cycle for r in c.replies.values()} != {paused.cycle}:
            fail(f"replies at cycles {sorted({r.cycle for r in c.replies.values()})}, wanted {paused.cycle}")
        c.wait("scu0 a step after the push", lambda: c.units[-1].cycle > push.cycle + TCY_PER_MS)
        c.wait("bus frames from the babble", lambda: c.buses and c.buses[-1].frames > 0)
        u = c.units[-1]
        # 2 N forward on the trunk, 0.32 m up: the right foot's centre of
        # pressure 2 x 0.32 / 32.362 = 19.777 mm forward of the sensors'
        # mean (Body.PushMovesTheCentreOfPressureAndLoadsTheAnkles), its
        # 16.181 N unchanged.  The legs then give under the push's moment
        # (0.29 N m at each ankle) as their P loops droop (V3, W7): at most
        # 0.29 / (11.09 - 3.65) = 0.039 rad, which moves the centre of mass
        # up to sin(0.039) 0.520 / 3.3 = 6.1 mm further; asked within 8.
        shift = u.cop_mm[1] - (-0.25)
        if not u.cop_valid or not 19.777 - 0.5 <= shift <= 19.777 + 8 or \
                abs(sum(u.foot_newtons) - 3.3 * 9.80665 / 2) > 1e-6:
            fail(f"scu0 foot {list(u.foot_newtons)} N, CoP {list(u.cop_mm)} (valid {u.cop_valid})")
    finally:
        sim.send_signal(signal.SIGINT)
        out, err = sim.communicate(timeout=60)
    if sim.returncode != 0:
        fail(f"phua-sim exit {sim.returncode}: {err.strip()}")
    j = json.loads(out)
    if j["can_bus"]["frames"] == 0 or "7 commands" not in err:
        fail(f"after the fault: {j['can_bus']['frames']} frames; stderr {err.strip()}")
    print(f"ok: pause at cycle {paused.cycle}, 7 commands answered there, the push's CoP, "
          f"{j['can_bus']['frames']} frames from the injected babble")


def check_runner(build):
    """Two slaves for 0.2 s: a message per MCU every 20 ms, 10 each, the
    last at the end (the end is a 20 ms boundary, so nothing more)."""
    import lcm
    import phua
    fw = f"{build}/firmware/slave.so"
    with tempfile.TemporaryDirectory() as d:
        log = os.path.join(d, "run.lcmlog")
        logger = Background(["lcm-logger", "-q", f"--lcm-url={URL}", log])
        j = json.loads(run_ok([f"{build}/bin/pic18sim", fw, fw, "--seconds", "0.2", "--json", "--can-bitrate",
                               "1000000", "--threads", "1", "--lcm", URL]).stdout)
        logger.stop()
        by = {}
        for e in lcm.EventLog(log, "r"):
            if e.channel.startswith("PIC18_"):
                t = phua.bus_state_t if e.channel == "PIC18_BUS_STATE" else phua.mcu_state_t
                by.setdefault(e.channel, []).append(t.decode(e.data))
    for i, m in enumerate(j["mcus"]):
        msgs = by.get(f"PIC18_MCU{i}_STATE", [])
        check_stamps(msgs, j["cycles"])
        if len(msgs) != 10 or msgs[-1].cycle != j["cycles"] or msgs[-1].name != m["name"]:
            fail(f"mcu{i}: {len(msgs)} messages, last at {msgs[-1].cycle if msgs else None}")
        last = msgs[-1]
        if last.isr_count[0] != m["isr"]["high"]["count"] or last.isr_max_cycles_run[0] != m["isr"]["high"]["max_cycles"]:
            fail(f"mcu{i}: ISR {last.isr_count[0]} / {last.isr_max_cycles_run[0]}, summary {m['isr']['high']}")
        if (last.can_state, last.can_tec, last.can_rec) != (m["can"]["state"], m["can"]["tec"], m["can"]["rec"]):
            fail(f"mcu{i}: CAN {last.can_state}, summary {m['can']}")
    bus = by.get("PIC18_BUS_STATE", [])
    if len(bus) != 10 or bus[-1].frames != j["can_bus"]["frames"]:
        fail(f"{len(bus)} bus messages, summary {j['can_bus']}")
    print(f"ok: pic18sim: 2 MCUs x 10 messages and 10 bus messages, figures as the summary's")


def check_runner_commands(build):
    fw = f"{build}/firmware/slave.so"
    sim = subprocess.Popen([f"{build}/bin/pic18sim", fw, "--pace", "1", "--seconds", "60", "--can-bitrate", "1000000",
                            "--lcm", URL],
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        c = Client("PIC18")
        c.wait("mcu0 message", lambda: c.mcus)
        paused = c.send(1, "pause")
        expect(paused, True, "paused")
        expect(c.send(2, "foot 0 1 1 1 1"), False, "foot: pic18sim has no leg (phua-sim and the scope's boards have)")
        expect(c.send(3, "fault babble:node=1:id=0x7FF"), False, "fault: CAN fault names node 1, which is not attached")
        expect(c.send(4, "resume"), True, "resumed")
        c.wait("mcu0 after the resume", lambda: c.mcus[-1].cycle > paused.cycle)
    finally:
        sim.send_signal(signal.SIGINT)
        out, err = sim.communicate(timeout=60)
    if sim.returncode != 0 or "stopped by a signal" not in out or "4 commands" not in err:
        fail(f"pic18sim exit {sim.returncode}: {err.strip()}")
    print(f"ok: pic18sim paused at cycle {paused.cycle}, refused foot and a fault on a missing node, resumed")


def scope_figures(text):
    """Per unit: period counts per servo, the last sensor packet 0's
    positions and currents, the true angles (%.2f); the bus's frames and
    the sensor packets 0 the stand-in received."""
    units = {u: {"periods": [0] * 3, "true": [0.0] * 3} for u in range(8)}
    for line in text.splitlines():
        w = line.split()
        if len(w) > 3 and w[2] == "period" and w[0].startswith("u"):
            u, s = w[0][1:].split(".servo")
            units[int(u)]["periods"][int(s)] = int(w[3])
        elif "last sensor packet 0: positions" in line:
            nums = line.split("positions")[1].replace("deg, currents", "").split()
            units[int(w[0][1:])].update(positions=[int(n) for n in nums[:3]], currents=[int(n) for n in nums[3:]])
        elif len(w) == 6 and w[2:4] == ["true", "angle"]:
            units[int(w[0][1:])]["true"][int(w[1][5:])] = float(w[4])
        elif line.startswith("CAN bus:"):
            frames = int(w[2])
        elif line.startswith("master stand-in:"):
            packets0 = int(line.split("received ")[1].split()[0])
    return units, frames, packets0


def check_scope(build):
    """The robot board for 3 s: a message per unit and bus at each 20 ms
    period's end, 3 s / 20 ms = 150, the last at the end."""

    def run():
        # A receive buffer of 4 MiB (as far as net.core.rmem_max allows), one
        # host thread and --pace 3: unpaced, the run is a burst of 1 350
        # datagrams in under 0.2 s, and a logger that loses the core for
        # that long (ctest runs two tests on this 2-core machine) loses
        # dozens; paced, they come over a second.
        with tempfile.TemporaryDirectory() as d:
            log = os.path.join(d, "run.lcmlog")
            logger = Background(["lcm-logger", "-q", f"--lcm-url={URL}&recv_buf_size=4194304", log])
            out = run_ok([f"{build}/bin/scope", "--board", "robot", "--seconds", "3", "--threads", "1", "--pace", "3",
                          "--lcm", URL]).stdout
            logger.stop()
            by = read_log(log)
        return (out, by), [{ch: len(m) for ch, m in by.items()}]

    expected = {f"PHUA_SCU{u}_STATE": 150 for u in range(8)} | {"PHUA_BUS_STATE": 150}
    out, by = udp_retries(run, expected)
    units, frames, packets0 = scope_figures(out)
    for u, want in units.items():
        msgs = by.get(f"PHUA_SCU{u}_STATE", [])
        check_stamps(msgs, 30_000_000)
        if len(msgs) != 150 or msgs[-1].cycle != 30_000_000:
            fail(f"scu{u}: {len(msgs)} messages, the last at {msgs[-1].cycle if msgs else None}")
        last = msgs[-1]
        got = {"periods": list(last.pwm_periods), "positions": list(last.angle_measured_deg),
               "currents": list(last.current_measured), "true": [float(f"{a:.2f}") for a in last.angle_true_deg]}
        if not last.sensor0_seen or got != want:
            fail(f"scu{u}: messages say {got}, the scope printed {want}")
    heard = sum(by[f"PHUA_SCU{u}_STATE"][-1].sensor0_packets for u in units)
    if heard != packets0:
        fail(f"the units' messages count {heard} sensor packets 0, the stand-in received {packets0}")
    bus = by.get("PHUA_BUS_STATE", [])
    if len(bus) != 150 or bus[-1].frames != frames or sum(b.frames_since for b in bus) != frames:
        fail(f"{len(bus)} bus messages, last {bus[-1].frames if bus else None} frames; the scope printed {frames}")
    print(f"ok: scope robot: 8 units x 150 and 150 bus messages; periods, sensor packets, true angles and "
          f"{frames} frames as printed")


def check_noroute(build):
    run_ok(["ip", "route", "del", "224.0.0.0/4", "dev", "lo"])
    r = subprocess.run([f"{build}/bin/phua-sim", "--seconds", "1", "--lcm", URL], capture_output=True, text=True,
                       timeout=60)
    last = r.stderr.strip().splitlines()[-1] if r.stderr.strip() else ""
    want = f"phua-sim: --lcm {URL}: LCM could not start (for udpm:// see docs/telemetry.md, multicast)"
    if r.returncode != 1 or last != want or r.stdout:
        fail(f"exit {r.returncode}, last line '{last}', stdout '{r.stdout[:80]}'")
    print("ok: no multicast route: exit 1, " + last)


def main():
    if len(sys.argv) != 4:
        print(__doc__)
        sys.exit(2)
    check, build, types = sys.argv[1], os.path.abspath(sys.argv[2]), sys.argv[3]
    in_private_netns()
    sys.path.insert(0, types)
    checks = {"log": check_log, "same": check_same, "commands": check_commands, "runner": check_runner,
              "runner_commands": check_runner_commands, "scope": check_scope, "noroute": check_noroute}
    checks[check](build)


if __name__ == "__main__":
    main()
