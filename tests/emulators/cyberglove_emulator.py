#!/usr/bin/env python3
"""CyberGlove emulator on a pseudo-terminal (contract: shared/reference/cyberglove.md).

Creates a pty, makes the slave raw before printing "PTY <slave path>" on stdout, keeps the
slave open and answers the CyberGlove binary protocol on the master side:
  G            poll: 'G' + N values (1..254) + [5-byte timestamp if D] + [status if U] + 00
  S            stream the same body with an 'S' header at the period set by T / 't a b'
  ^c or 0x03   stop streaming; ^I / ^R reply '^' X CR LF 00
  ?X           queries S N G K M T P V R B U D F L J (unknown: 'e' '?' 00)
  N U D F L J B W Q (1 byte), M P (3 bytes), T (4 bytes): set, reply X 00
  lower-case ASCII lines up to CR (t a b, u 0/1, f 0/1): applied, answered with CR LF
If the client's termios speed differs from --baud, every reply is noise (wrong-baud client).

Test control lines on stdin (each acknowledged with "OK <line>" on stdout):
  values v0 v1 ...   the sensor values of every following sample (N values, 1..254)
  sine               sensor values follow sines again (the default)
  unplug / plug      G answers 'G' 'e' 'g' 00 and ?G reports 1 / back to normal
  sample-error       G answers 'G' 'e' 's' 00 once
  garbage N          prefix the next reply with N random bytes
  noise              answer everything with noise from now on
  die                exit at once with code 3, without any clean-up (the pty hangs up)
Only the Python standard library is used.
"""
import argparse
import math
import os
import random
import select
import sys
import termios
import time
import tty

BAUDS = {
    termios.B1200: 1200, termios.B2400: 2400, termios.B4800: 4800, termios.B9600: 9600,
    termios.B19200: 19200, termios.B38400: 38400, termios.B57600: 57600,
    termios.B115200: 115200, termios.B230400: 230400,
}
ONE_BYTE_SETS = b"NUDFLJBWQ"


class Glove:
    def __init__(self, args, master, slave):
        self.args = args
        self.master = master
        self.slave = slave
        self.n = args.sensors
        self.settings = {"N": self.n, "U": 0, "D": 0, "F": 1, "L": 1, "J": 1, "B": 1, "W": 0,
                         "Q": 0, "R": 1}
        self.masks = {"K": b"\xff\xff\x3f", "M": b"\xff\xff\x3f", "P": b"\x00\x00\x00"}
        self.period_ab = (1152, 1)  # 100 Hz
        self.values = None
        self.plugged = True
        self.sample_error = False
        self.garbage = 0
        self.noise = False
        self.streaming = False
        self.next_stream = 0.0
        self.start = time.monotonic()
        self.inbuf = bytearray()
        self.rng = random.Random(42)

    # ---- output -------------------------------------------------------------------------
    def baud_ok(self):
        speed = termios.tcgetattr(self.slave)[5]
        return BAUDS.get(speed) == self.args.baud

    def send(self, data):
        if self.noise or not self.baud_ok():
            data = bytes(self.rng.randrange(256) for _ in range(max(4, len(data))))
        if self.garbage:
            data = bytes(self.rng.randrange(1, 256) for _ in range(self.garbage)) + data
            self.garbage = 0
        os.write(self.master, data)

    # ---- samples ------------------------------------------------------------------------
    def sensor_values(self):
        if self.values is not None:
            return bytes(self.values)
        t = time.monotonic() - self.start
        return bytes(max(1, min(254, int(128 + 100 * math.sin(2 * math.pi * 0.5 * t + i))))
                     for i in range(self.n))

    def timestamp(self):
        ms = int((time.monotonic() - self.start) * 1000) & 0xFFFFFFFF
        raw = [(ms >> (8 * i)) & 0xFF for i in range(4)]
        flag = 0
        for i in range(4):
            if raw[i] == 0:
                flag |= 1 << i
                raw[i] = 1
        return bytes([flag] + raw)

    def status(self):
        return (1 if self.plugged else 0) | 0x02 | (0x04 if self.settings["L"] else 0)

    def record(self, header):
        if self.args.shadow_v2 and header == b"S":
            return b"S" + self.sensor_values() + bytes([self.status(), 0x01, 0x01]) + b"\x00"
        body = self.sensor_values()
        if self.settings["D"]:
            body += self.timestamp()
        if self.settings["U"]:
            body += bytes([self.status()])
        return header + body + b"\x00"

    def poll_reply(self):
        if not self.plugged:
            return b"Geg\x00"
        if self.sample_error:
            self.sample_error = False
            return b"Ges\x00"
        return self.record(b"G")

    # ---- input --------------------------------------------------------------------------
    def query(self, x):
        c = chr(x)
        if c == "S":
            return bytes([self.n])
        if c == "G":
            return bytes([3 if self.plugged else 1])
        if c in self.settings:
            return bytes([self.settings[c]])
        if c in self.masks:
            return self.masks[c]
        if c == "T":
            a, b = self.period_ab
            return bytes([a & 0xFF, a >> 8, b & 0xFF, b >> 8])
        if c == "V":
            return b"1.0"
        return None

    def period(self):
        a, b = self.period_ab
        return max(a * b / 115200.0, 0.002)

    def handle_input(self):
        """Consumes complete commands from inbuf; leaves an incomplete one in place."""
        buf = self.inbuf
        while buf:
            c = buf[0]
            if c == 0x03:
                self.streaming = False
                del buf[:1]
            elif c == ord("G"):
                del buf[:1]
                self.send(self.poll_reply())
            elif c == ord("S"):
                del buf[:1]
                self.streaming = True
                self.next_stream = time.monotonic()
            elif c == ord("^"):
                if len(buf) < 2:
                    return
                x = buf[1]
                del buf[:2]
                if x == ord("c"):
                    self.streaming = False
                else:
                    self.send(b"^" + bytes([x]) + b"\r\n\x00")
            elif c == ord("?"):
                if len(buf) < 2:
                    return
                x = buf[1]
                del buf[:2]
                value = self.query(x)
                self.send(b"e?\x00" if value is None else b"?" + bytes([x]) + value + b"\x00")
            elif c in ONE_BYTE_SETS:
                if len(buf) < 2:
                    return
                x, v = chr(c), buf[1]
                del buf[:2]
                self.settings[x] = v
                self.send(bytes([c]) + b"\x00")
            elif c in b"MP":
                if len(buf) < 4:
                    return
                self.masks[chr(c)] = bytes(buf[1:4])
                del buf[:4]
                self.send(bytes([c]) + b"\x00")
            elif c == ord("T"):
                if len(buf) < 5:
                    return
                a = buf[1] | buf[2] << 8
                b = buf[3] | buf[4] << 8
                self.period_ab = (a, b)
                del buf[:5]
                self.send(b"T\x00")
            elif ord("a") <= c <= ord("z"):
                end = buf.find(b"\r")
                if end < 0:
                    if len(buf) > 64:
                        del buf[:]
                    return
                self.ascii_line(bytes(buf[:end]).decode("ascii", "replace"))
                del buf[:end + 1]
                self.send(b"\r\n")
            else:
                del buf[:1]  # unknown byte: ignored

    def ascii_line(self, line):
        parts = line.split()
        if len(parts) == 3 and parts[0] == "t":
            self.period_ab = (int(parts[1]), int(parts[2]))
        elif len(parts) == 2 and parts[0] == "u":
            self.settings["U"] = int(parts[1])
        elif len(parts) == 2 and parts[0] == "f":
            self.settings["F"] = int(parts[1])

    def control(self, line):
        parts = line.split()
        if not parts:
            return
        cmd = parts[0]
        if cmd == "values":
            vals = [int(p) for p in parts[1:]]
            if len(vals) != self.n or not all(1 <= v <= 254 for v in vals):
                print("ERR values need %d numbers in 1..254" % self.n, flush=True)
                return
            self.values = vals
        elif cmd == "sine":
            self.values = None
        elif cmd == "unplug":
            self.plugged = False
        elif cmd == "plug":
            self.plugged = True
        elif cmd == "sample-error":
            self.sample_error = True
        elif cmd == "garbage":
            self.garbage = int(parts[1])
        elif cmd == "noise":
            self.noise = True
        elif cmd == "die":
            os._exit(3)
        else:
            print("ERR unknown control " + cmd, flush=True)
            return
        print("OK " + line.strip(), flush=True)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sensors", type=int, choices=(18, 22), default=22)
    ap.add_argument("--baud", type=int, default=115200)
    ap.add_argument("--idle", type=float, default=30.0,
                    help="exit after this many seconds without input from the client or stdin")
    ap.add_argument("--shadow-v2", action="store_true",
                    help="stream 26-byte Shadow CyberGlove 2 records")
    args = ap.parse_args()

    master, slave = os.openpty()
    tty.setraw(slave)  # cfmakeraw before the path is published
    attrs = termios.tcgetattr(slave)
    attrs[4] = attrs[5] = termios.B115200 if args.baud != 115200 else termios.B38400
    termios.tcsetattr(slave, termios.TCSANOW, attrs)  # the client must set the speed itself
    glove = Glove(args, master, slave)
    print("PTY " + os.ttyname(slave), flush=True)

    last_input = time.monotonic()
    stdin_open = True
    while True:
        now = time.monotonic()
        if now - last_input > args.idle:
            return 0
        timeout = 0.1
        if glove.streaming:
            timeout = max(0.0, min(timeout, glove.next_stream - now))
        fds = [master] + ([sys.stdin] if stdin_open else [])
        ready, _, _ = select.select(fds, [], [], timeout)
        if master in ready:
            try:
                data = os.read(master, 4096)
            except OSError:
                data = b""
            if data:
                last_input = time.monotonic()
                glove.inbuf.extend(data)
                glove.handle_input()
        if sys.stdin in ready:
            line = sys.stdin.readline()
            if not line:
                stdin_open = False  # the test closed our stdin: exit
                return 0
            last_input = time.monotonic()
            glove.control(line)
        if glove.streaming and time.monotonic() >= glove.next_stream:
            glove.send(glove.record(b"S"))
            glove.next_stream += glove.period()


if __name__ == "__main__":
    sys.exit(main())
