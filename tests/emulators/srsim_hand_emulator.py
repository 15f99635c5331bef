#!/usr/bin/env python3
"""Shadow hand emulator speaking SRSIM-CAN v1 (shared/reference/srsim-can.md) with python-can.

The hand logic talks to a python-can ``BusABC``. Transports (--transport):
  slcan-pty   creates a pty, makes the slave raw, prints "PTY <slave path>" and acts as the
              slcan *adapter* on the master: acknowledges C/Sn/O with CR, refuses bad lines
              with BEL, forwards 't'/'T' frames (acknowledged 'z'/'Z') once the channel is open.
              The host (graspsim: spec slcan-pty:<path>) is the slcan client, as with a real
              USB-CAN dongle.
  socketcand  listens on 127.0.0.1 (--port, 0 = any), prints "TCP 127.0.0.1:<port>" and acts
              as a socketcand *server* in raw mode: '< hi >', '< open CH >' -> '< ok >',
              '< rawmode >' -> '< ok >', then '< frame ID SEC.USEC HEXDATA >' out and
              '< send ID LEN B0 B1 ... >' in.
  socketcan   python-can's own socketcan interface on --channel (needs a vcan-capable kernel).

Model: 24 joints with first-order dynamics (time constant --tau) towards their clamped
targets, a deadband (param 5, 0.01 deg), flexor/extensor pressures 2000 +/- 20 mbar per degree
(0xFFFF for --spring-return joints), fingertip tactiles from the finger's flexion. HEARTBEAT
(run, v1) first, then at --heartbeat-hz. JOINT_STATE, MUSCLE_PRESS and TACTILE at their rates.
TEST_SHUTDOWN (0x7E0) makes the emulator close its side and exit 0; the host detaching
(slcan 'C', TCP EOF) also ends it with 0.

Test control lines on stdin (acknowledged "OK <line>"): fault (heartbeat state 2, joint 0
fault flag), clear, silent (stop sending, keep listening), talk, die (exit 3 at once).
"""
import argparse
import math
import os
import select
import socket
import struct
import sys
import time
import tty

import can

N_JOINTS = 24
NO_MUSCLE = 0xFFFF
# (min, max) degrees per joint index, the emulator's own limit table
LIMITS = ([(0, 90), (0, 90), (0, 90), (-25, 25)] * 3
          + [(0, 90), (0, 90), (0, 90), (-25, 25), (0, 45)]
          + [(0, 90), (-40, 40), (-15, 15), (0, 75), (-60, 60)]
          + [(-45, 35), (-30, 10)])
FINGER_JOINTS = [(0, 1, 2), (4, 5, 6), (8, 9, 10), (12, 13, 14), (17, 18)]  # FF MF RF LF TH
# param id -> (min, max, default)
PARAMS = {1: (0, 0x7FFF, 100), 2: (0, 0x7FFF, 0), 3: (0, 0x7FFF, 0), 4: (0, 0x7FFF, 1000),
          5: (0, 0x7FFF, 0), 6: (-0x8000, 0x7FFF, 0), 7: (0, 15, 0), 8: (0, 0x7FFF, 4000)}


class Detached(Exception):
    """The host went away."""


class SlcanPtyAdapter(can.BusABC):
    """The adapter side of slcan on a pty master."""

    def __init__(self, channel=None, **kwargs):
        self.master, self.slave = os.openpty()
        tty.setraw(self.slave)  # raw before the path is published; slave stays open
        self.path = os.ttyname(self.slave)
        self.buf = bytearray()
        self.open = False
        self.was_open = False
        super().__init__(channel=self.path, **kwargs)
        self.channel_info = "slcan adapter on " + self.path

    def ready(self):
        return self.open

    def _write(self, data):
        os.write(self.master, data)

    def send(self, msg, timeout=None):
        if not self.open:
            return
        if msg.is_extended_id:
            line = "T%08X%d" % (msg.arbitration_id, msg.dlc)
        else:
            line = "t%03X%d" % (msg.arbitration_id, msg.dlc)
        line += "".join("%02X" % b for b in msg.data[:msg.dlc]) + "\r"
        self._write(line.encode("ascii"))

    def _line(self, text):
        """Handles one line; returns a Message or None."""
        if text == "":
            self._write(b"\r")
        elif text == "C":
            self._write(b"\r")
            if self.open:
                self.open = False
                raise Detached("slcan host closed the channel")
        elif text == "O":
            self.open = True
            self.was_open = True
            self._write(b"\r")
        elif text[0] == "S" and len(text) == 2 and text[1] in "012345678":
            self._write(b"\r")
        elif text[0] in "tT" and self.open:
            n = 3 if text[0] == "t" else 8
            try:
                ident = int(text[1:1 + n], 16)
                dlc = int(text[1 + n])
                data = bytes.fromhex(text[2 + n:2 + n + 2 * dlc])
                if dlc > 8 or len(data) != dlc or len(text) != 2 + n + 2 * dlc:
                    raise ValueError(text)
            except ValueError:
                self._write(b"\a")
                return None
            self._write(b"z\r" if text[0] == "t" else b"Z\r")
            return can.Message(arbitration_id=ident, is_extended_id=text[0] == "T",
                               data=data, timestamp=time.time())
        else:
            self._write(b"\a")
        return None

    def _recv_internal(self, timeout):
        deadline = time.monotonic() + (timeout or 0)
        while True:
            end = self.buf.find(b"\r")
            while end >= 0:
                text = self.buf[:end].decode("ascii", "replace")
                del self.buf[:end + 1]
                msg = self._line(text)
                if msg is not None:
                    return msg, False
                end = self.buf.find(b"\r")
            left = deadline - time.monotonic()
            r, _, _ = select.select([self.master], [], [], max(0.0, left))
            if not r:
                return None, False
            try:
                data = os.read(self.master, 4096)
            except OSError as e:
                raise Detached("pty: %s" % e)
            if not data:
                raise Detached("pty closed")
            self.buf.extend(data)
            if len(self.buf) > 4096:
                del self.buf[:]

    def shutdown(self):
        super().shutdown()
        os.close(self.master)
        os.close(self.slave)


class SocketcandServer(can.BusABC):
    """The server side of socketcand raw mode for one client."""

    def __init__(self, channel="can0", port=0, **kwargs):
        self.listener = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
        self.listener.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        self.listener.bind(("127.0.0.1", port))
        self.listener.listen(1)
        self.port = self.listener.getsockname()[1]
        self.conn = None
        self.buf = bytearray()
        self.raw = False
        self.channel_name = channel
        super().__init__(channel=channel, **kwargs)
        self.channel_info = "socketcand server on 127.0.0.1:%d" % self.port

    def ready(self):
        return self.raw

    def accept(self, timeout):
        self.listener.settimeout(timeout)
        self.conn, _ = self.listener.accept()
        self.conn.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
        self.conn.sendall(b"< hi >")

    def send(self, msg, timeout=None):
        if not self.raw:
            return
        ident = ("%08X" if msg.is_extended_id else "%03X") % msg.arbitration_id
        t = time.time()
        data = "".join("%02X" % b for b in msg.data[:msg.dlc])
        self.conn.sendall(("< frame %s %d.%06d %s >" % (ident, int(t), int(t * 1e6) % 1000000,
                                                        data)).encode("ascii"))

    def _command(self, body):
        parts = body.split()
        if not parts:
            return None
        if parts[0] == "open" and len(parts) == 2:
            self.conn.sendall(b"< ok >")
        elif parts[0] == "rawmode":
            self.raw = True
            self.conn.sendall(b"< ok >")
        elif parts[0] == "send" and self.raw and len(parts) >= 3:
            try:
                ident = int(parts[1], 16)
                dlc = int(parts[2])
                data = bytes(int(p, 16) for p in parts[3:])
                if len(data) != dlc or dlc > 8:
                    raise ValueError(body)
            except ValueError:
                self.conn.sendall(b"< error bad send >")
                return None
            return can.Message(arbitration_id=ident, is_extended_id=len(parts[1]) > 3,
                               data=data, timestamp=time.time())
        else:
            self.conn.sendall(b"< error unknown command >")
        return None

    def _recv_internal(self, timeout):
        deadline = time.monotonic() + (timeout or 0)
        while True:
            start = self.buf.find(b"<")
            end = self.buf.find(b">", start + 1) if start >= 0 else -1
            while start >= 0 and end >= 0:
                body = self.buf[start + 1:end].decode("ascii", "replace").strip()
                del self.buf[:end + 1]
                msg = self._command(body)
                if msg is not None:
                    return msg, False
                start = self.buf.find(b"<")
                end = self.buf.find(b">", start + 1) if start >= 0 else -1
            left = deadline - time.monotonic()
            r, _, _ = select.select([self.conn], [], [], max(0.0, left))
            if not r:
                return None, False
            try:
                data = self.conn.recv(4096)
            except OSError as e:
                raise Detached("tcp: %s" % e)
            if not data:
                raise Detached("tcp closed")
            self.buf.extend(data)

    def shutdown(self):
        super().shutdown()
        if self.conn is not None:
            self.conn.close()
        self.listener.close()


class Hand:
    def __init__(self, args):
        self.args = args
        self.angle = [0.0] * N_JOINTS
        self.target = [0.0] * N_JOINTS
        self.at_limit = [False] * N_JOINTS
        self.params = [{p: d for p, (_, _, d) in PARAMS.items()} for _ in range(N_JOINTS)]
        self.seq = 0
        self.fault = False
        self.silent = False
        self.spring = set(args.spring_return)

    def set_target(self, j, centi):
        lo, hi = LIMITS[j]
        deg = centi / 100.0
        self.target[j] = min(hi, max(lo, deg))
        self.at_limit[j] = deg < lo or deg > hi

    def step(self, dt):
        k = 1.0 - math.exp(-dt / self.args.tau)
        for j in range(N_JOINTS):
            err = self.target[j] - self.angle[j]
            if abs(err) * 100.0 > self.params[j][5]:
                self.angle[j] += err * k

    def joint_state(self, j):
        flags = (1 if self.at_limit[j] else 0) | (2 if self.fault and j == 0 else 0)
        data = struct.pack("<hhBB", int(round(self.angle[j] * 100)),
                           int(round(self.target[j] * 100)), flags, self.seq)
        return can.Message(arbitration_id=0x040 + j, is_extended_id=False, data=data)

    def pressure(self, j):
        if j in self.spring:
            flex = ext = NO_MUSCLE
        else:
            flex = int(min(4000, max(0, 2000 + 20 * self.angle[j])))
            ext = int(min(4000, max(0, 2000 - 20 * self.angle[j])))
        return can.Message(arbitration_id=0x060 + j, is_extended_id=False,
                           data=struct.pack("<HH", flex, ext))

    def tactile(self, f):
        raw = int(min(4095, max(0, 10 * sum(max(0.0, self.angle[j])
                                           for j in FINGER_JOINTS[f]))))
        return can.Message(arbitration_id=0x0E0 + f, is_extended_id=False,
                           data=struct.pack("<H", raw))

    def heartbeat(self):
        return can.Message(arbitration_id=0x700, is_extended_id=False,
                           data=bytes([2 if self.fault else 1, 1]))

    def param_reply(self, j, param, value, status):
        return can.Message(arbitration_id=0x0A0 + j, is_extended_id=False,
                           data=struct.pack("<BiB", param, value, status))

    def handle(self, msg, out):
        """Handles one host frame; appends replies to out; returns False on TEST_SHUTDOWN."""
        if msg.is_extended_id or msg.is_remote_frame:
            return True
        ftype, index = msg.arbitration_id >> 5, msg.arbitration_id & 0x1F
        data = bytes(msg.data)
        if msg.arbitration_id == 0x7E0:
            return False
        if ftype == 0x01 and index < N_JOINTS and len(data) == 2:
            self.set_target(index, struct.unpack("<h", data)[0])
        elif ftype == 0x04 and index < N_JOINTS and len(data) == 5:
            param, value = struct.unpack("<Bi", data)
            if param not in PARAMS:
                out.append(self.param_reply(index, param, 0, 1))
            else:
                lo, hi, _ = PARAMS[param]
                if lo <= value <= hi:
                    self.params[index][param] = value
                    out.append(self.param_reply(index, param, value, 0))
                else:
                    out.append(self.param_reply(index, param, self.params[index][param], 2))
        elif ftype == 0x06 and index < N_JOINTS and len(data) == 1:
            param = data[0]
            if param in PARAMS:
                out.append(self.param_reply(index, param, self.params[index][param], 0))
            else:
                out.append(self.param_reply(index, param, 0, 1))
        elif msg.arbitration_id == 0x100 and len(data) == 0:
            out.extend(self.joint_state(j) for j in range(N_JOINTS))
            out.extend(self.pressure(j) for j in range(N_JOINTS))
            out.extend(self.tactile(f) for f in range(5))
        return True

    def control(self, line):
        cmd = line.strip()
        if cmd == "fault":
            self.fault = True
        elif cmd == "clear":
            self.fault = False
        elif cmd == "silent":
            self.silent = True
        elif cmd == "talk":
            self.silent = False
        elif cmd == "die":
            os._exit(3)
        else:
            print("ERR unknown control " + cmd, flush=True)
            return
        print("OK " + cmd, flush=True)


def run(bus, hand, args):
    """The main loop; returns when the host detaches or sends TEST_SHUTDOWN."""
    periods = {"state": 1.0 / args.state_hz, "press": 1.0 / args.press_hz,
               "tactile": 1.0 / args.tactile_hz, "heartbeat": 1.0 / args.heartbeat_hz}
    now = time.monotonic()
    due = {k: now for k in periods}
    last = now
    stdin_open = True
    while True:
        out = []
        msg = bus.recv(timeout=0.002)
        while msg is not None:
            if not hand.handle(msg, out):
                return "shutdown"
            msg = bus.recv(timeout=0)
        if stdin_open:
            r, _, _ = select.select([sys.stdin], [], [], 0)
            if r:
                line = sys.stdin.readline()
                if line:
                    hand.control(line)
                else:
                    stdin_open = False
        now = time.monotonic()
        hand.step(now - last)
        last = now
        if bus.ready():
            if now >= due["heartbeat"]:
                out.append(hand.heartbeat())
                due["heartbeat"] += periods["heartbeat"]
            if now >= due["state"]:
                hand.seq = (hand.seq + 1) & 0xFF
                out.extend(hand.joint_state(j) for j in range(N_JOINTS))
                due["state"] = max(due["state"] + periods["state"], now)
            if now >= due["press"]:
                out.extend(hand.pressure(j) for j in range(N_JOINTS))
                due["press"] = max(due["press"] + periods["press"], now)
            if now >= due["tactile"]:
                out.extend(hand.tactile(f) for f in range(5))
                due["tactile"] = max(due["tactile"] + periods["tactile"], now)
        else:
            due = {k: now for k in periods}  # the first heartbeat goes out on open
        if not hand.silent:
            for m in out:
                bus.send(m)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--transport", choices=("slcan-pty", "socketcand", "socketcan"),
                    default="slcan-pty")
    ap.add_argument("--channel", default="can0")
    ap.add_argument("--port", type=int, default=0)
    ap.add_argument("--tau", type=float, default=0.15, help="joint time constant, s")
    ap.add_argument("--state-hz", type=float, default=100.0)
    ap.add_argument("--press-hz", type=float, default=50.0)
    ap.add_argument("--tactile-hz", type=float, default=20.0)
    ap.add_argument("--heartbeat-hz", type=float, default=1.0)
    ap.add_argument("--spring-return", type=int, nargs="*", default=[])
    ap.add_argument("--connect-timeout", type=float, default=15.0)
    args = ap.parse_args()

    if args.transport == "slcan-pty":
        bus = SlcanPtyAdapter()
        print("PTY " + bus.path, flush=True)
    elif args.transport == "socketcand":
        bus = SocketcandServer(channel=args.channel, port=args.port)
        print("TCP 127.0.0.1:%d" % bus.port, flush=True)
        bus.accept(args.connect_timeout)
    else:
        bus = can.Bus(interface="socketcan", channel=args.channel)
        bus.ready = lambda: True
    hand = Hand(args)
    try:
        why = run(bus, hand, args)
    except Detached as e:
        why = str(e)
    bus.shutdown()
    print("EXIT " + why, flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
