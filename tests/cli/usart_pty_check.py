#!/usr/bin/env python3
"""The runner's --usart-pty end to end, as a serial program sees it: open the
pty with termios at 115200 Bd, write bytes, read the echo of the firmware.
Usage: usart_pty_check.py CHECK PIC18SIM FIRMWARE
  timed:        --seconds 3 --pace 1 (real time): the run ends by itself (echo firmware)
  signal:       no duration, --pace 0: the run ends cleanly on SIGINT (echo firmware)
  flood:        256 KiB at once: the far end's queue drops what does not fit (echo firmware)
  receiver-off: a firmware that never enables its receiver: the bytes are never read"""
import json
import os
import select
import signal
import subprocess
import sys
import tempfile
import termios
import time
import tty


def fail(msg):
    print("FAIL: " + msg)
    sys.exit(1)


def open_serial(path):
    fd = os.open(path, os.O_RDWR | os.O_NOCTTY)
    tty.setraw(fd)
    attrs = termios.tcgetattr(fd)
    attrs[4] = attrs[5] = termios.B115200  # what pyserial would set; a pty ignores it
    termios.tcsetattr(fd, termios.TCSANOW, attrs)
    return fd


def read_exactly(fd, n, timeout):
    got = b""
    deadline = time.monotonic() + timeout
    while len(got) < n and time.monotonic() < deadline:
        ready, _, _ = select.select([fd], [], [], 0.1)
        if ready:
            got += os.read(fd, n - len(got))
    return got


def start(sim, fw, link, extra, json_summary=True):
    p = subprocess.Popen([sim, fw, "--usart-pty", link, *(["--json"] if json_summary else []), *extra],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    line = p.stderr.readline()
    if "USART on /dev/pts/" not in line or link not in line:
        p.kill()
        fail(f"no pty announced: {line!r}")
    print("ok:", line.strip())
    return p


def echo_through(link):
    fd = open_serial(link)
    msg = b"Hello through the pty\n" + bytes(range(256))
    # In chunks: at 115200 Bd the host sends 1.4 % faster than the firmware's
    # 113636 Bd echo, so a long burst would overrun the USART, as on a board.
    echo = b""
    for i in range(0, len(msg), 16):
        os.write(fd, msg[i:i + 16])
        echo += read_exactly(fd, len(msg[i:i + 16]), 10)
    os.close(fd)
    if echo != msg:
        fail(f"echo differs: sent {len(msg)} bytes, got {len(echo)}: {echo[:40]!r}...")
    print(f"ok: {len(msg)} bytes echoed")
    return len(msg)


def check_summary(p, n, signalled):
    out, err = p.communicate(timeout=30)
    if p.returncode != 0:
        fail(f"exit {p.returncode}: {err}")
    s = json.loads(out)
    usart = s["mcus"][0]["usart"]
    far = s["usart_pty"]
    if usart["received"] != n or usart["sent"] != n or far["host_sent"] != n or far["host_received"] != n:
        fail(f"counts: {usart} {far}")
    if usart["framing_errors"] or far["host_framing_errors"] or far["baud"] != 115200:
        fail(f"errors: {usart} {far}")
    if s["stopped_by_signal"] != signalled:
        fail(f"stopped_by_signal is {s['stopped_by_signal']}")
    print(f"ok: summary {usart}, {far}, {s['cycles']} cycles")
    return s


def write_all(link, data, timeout):
    """Writes data as fast as the pty takes it; what the firmware echoes is
    left unread."""
    fd = open_serial(link)
    os.set_blocking(fd, False)
    done, deadline = 0, time.monotonic() + timeout
    while done < len(data) and time.monotonic() < deadline:
        select.select([], [fd], [], 0.1)
        try:
            done += os.write(fd, data[done:])
        except BlockingIOError:
            pass
    os.close(fd)
    if done != len(data):
        fail(f"the pty took only {done} of {len(data)} bytes in {timeout} s")


def flood(sim, fw, link):
    """2 s paced: the runner reads 256 KiB within a few hundred boundaries
    (4096 bytes each), the line carries some 11.5 bytes per ms. Every byte
    is sent, dropped, queued (at most 4096) or on the line (one)."""
    n = 256 * 1024
    p = start(sim, fw, link, ["--usart-baud", "115200", "--seconds", "2", "--pace", "1"])
    write_all(link, bytes(range(256)) * (n // 256), 1.5)
    out, err = p.communicate(timeout=30)
    if p.returncode != 0:
        fail(f"exit {p.returncode}: {err}")
    far = json.loads(out)["usart_pty"]
    sent, dropped, unread = far["host_sent"], far["host_dropped"], far["host_unread"]
    if not sent + dropped <= n <= sent + dropped + 4096 + 1:
        fail(f"{n} bytes written, {sent} sent + {dropped} dropped + at most 4097 waiting: {far}")
    if unread > sent:
        fail(f"more bytes unread than sent: {far}")
    print(f"ok: {n} bytes written: {sent} sent ({unread} of them unread), {dropped} dropped")


def receiver_off(sim, fw, link):
    """The far end waits for the receiver's first enabling (decisions L2),
    which this firmware never does: all ten bytes stay unread."""
    p = start(sim, fw, link, ["--seconds", "1", "--pace", "1"], json_summary=False)
    write_all(link, b"0123456789", 0.5)
    out, err = p.communicate(timeout=30)
    if p.returncode != 0:
        fail(f"exit {p.returncode}: {err}")
    line = "usart: 0 bytes from the host dropped (queue full), 10 never read (receiver off)"
    if line not in out or "host sent 0," not in out:
        fail(f"the summary does not say {line!r}:\n{out}")
    print("ok:", line)


def main():
    check, sim, fw = sys.argv[1:]
    with tempfile.TemporaryDirectory() as tmp:
        link = os.path.join(tmp, "ttyPIC")
        if check == "timed":
            p = start(sim, fw, link, ["--usart-baud", "115200", "--seconds", "3", "--pace", "1"])
            n = echo_through(link)
            s = check_summary(p, n, False)
            if s["cycles"] != 30000000 or s["wall_seconds"] < 2.5:
                fail(f"a paced 3 s run took {s['wall_seconds']} s for {s['cycles']} cycles")
        elif check == "signal":
            p = start(sim, fw, link, ["--usart-baud", "115200", "--pace", "0"])
            n = echo_through(link)
            p.send_signal(signal.SIGINT)
            check_summary(p, n, True)
        elif check == "flood":
            flood(sim, fw, link)
        elif check == "receiver-off":
            receiver_off(sim, fw, link)
        else:
            fail("unknown check " + check)
        if os.path.lexists(link):
            fail("the symlink outlived the run")


if __name__ == "__main__":
    main()
