#!/usr/bin/python3
"""Modbus TCP emulator of a cell PLC program: robot axes and a vacuum or magnet tool.

It is the other side of PlcRobotControl and ModbusGripper, on the real protocol (pymodbus's
TCP server), with the default register maps of both plugins (docs/devices.md):

  robot   joints move toward the requested target at limited speed, the move request is
          acknowledged with its sequence number, busy / in position / safety ok / e-stop flags,
          a fault code, speed override, halt, fault reset, a heartbeat watchdog, digital outputs;
  tool    vacuum (or magnet) on, blow-off, vacuum level that builds when on and a part is at the
          cup, part present / vacuum ok, supply ok;
  rig     test-bench registers (holding registers 900..905) that inject faults, press the
          e-stop, put a part at the tool, make the tool lose the part, cut the air supply or cut
          the network link for a while.

Usage: plc_emulator.py [--host 127.0.0.1] [--port 0] [--joints 6] [--home q1,q2,...]
                       [--robot-offset N] [--tool-offset N] [--word-order high_first|low_first]
It prints "PLC emulator listening on HOST:PORT" once it accepts connections, and runs until
SIGTERM or SIGINT.
"""

import argparse
import asyncio
import logging
import signal
import sys
import time
import types

# python3-pymodbus imports pyserial at load for its serial server, which Debian installs only as a
# recommendation; the TCP server below never touches it.
try:
    import serial  # noqa: F401
    import serial_asyncio  # noqa: F401
except ImportError:
    sys.modules.setdefault("serial", types.ModuleType("serial"))
    _serial_asyncio = types.ModuleType("serial_asyncio")
    _serial_asyncio.create_serial_connection = None
    sys.modules["serial_asyncio"] = _serial_asyncio

from pymodbus.datastore import (ModbusSequentialDataBlock, ModbusServerContext,
                                ModbusSlaveContext)
from pymodbus.server.async_io import ModbusTcpServer

# Robot map (PlcRobotControl's defaults).
COIL_HALT, COIL_FAULT_RESET, COIL_OUTPUTS = 0, 1, 8
DI_BUSY, DI_IN_POSITION, DI_SAFETY_OK, DI_ESTOP = 0, 1, 2, 3
HR_MOVE_SEQ, HR_SEGMENT_MS, HR_OVERRIDE, HR_HEARTBEAT, HR_TARGET = 0, 1, 2, 3, 10
IR_ACK_SEQ, IR_FAULT, IR_ACTUAL = 0, 1, 10
COUNTS_PER_UNIT = 1_000_000  # joint values in micro-radians (micrometres for linear axes)

# Tool map (ModbusGripper's defaults).
COIL_TOOL_ON, COIL_BLOW_OFF = 100, 101
DI_PART_PRESENT, DI_SUPPLY_OK = 100, 101
IR_VACUUM = 100  # 0.1 kPa, signed

# Test-bench registers.
RIG_FAULT, RIG_ESTOP, RIG_PART_AT_TOOL, RIG_LOSE_PART, RIG_SUPPLY_FAULT, RIG_CUT_LINK_MS = range(
    900, 906)

# Fault codes of this PLC program.
FAULT_DRIVE, FAULT_FOLLOWING, FAULT_LIMIT_SWITCH, FAULT_WATCHDOG, FAULT_ESTOP = 1, 2, 3, 4, 5

VACUUM_HELD_KPA, VACUUM_OPEN_KPA, BLOW_OFF_KPA, VACUUM_OK_KPA = -65.0, -8.0, 20.0, -40.0
VACUUM_TIME_CONSTANT_S = 0.04


def to_words(value):
    v = int(round(value * COUNTS_PER_UNIT)) & 0xFFFFFFFF
    return [(v >> 16) & 0xFFFF, v & 0xFFFF]


def from_words(high, low):
    v = (high << 16) | low
    return (v - (1 << 32) if v & 0x80000000 else v) / COUNTS_PER_UNIT


def signed16(value):
    return int(round(value)) & 0xFFFF


class PlcProgram:
    """The PLC's cyclic program over its process image (the Modbus data blocks)."""

    def __init__(self, joints, home, max_speed, watchdog_s, robot_offset=0, tool_offset=0,
                 low_word_first=False):
        self.robot = robot_offset  # added to every robot address of the map
        self.tool = tool_offset  # added to every tool address of the map
        self.low_word_first = low_word_first
        self.coils = ModbusSequentialDataBlock(0, [0] * 1000)
        self.inputs = ModbusSequentialDataBlock(0, [0] * 1000)
        self.holding_regs = ModbusSequentialDataBlock(0, [0] * 1000)
        self.input_regs = ModbusSequentialDataBlock(0, [0] * 1000)
        self.context = ModbusServerContext(
            slaves=ModbusSlaveContext(di=self.inputs, co=self.coils, hr=self.holding_regs,
                                      ir=self.input_regs, zero_mode=True),
            single=True)
        self.joints = list(home) if home else [0.0] * joints
        self.start = list(self.joints)
        self.target = list(self.joints)
        self.max_speed = max_speed
        self.watchdog_s = watchdog_s
        self.moving = False
        self.elapsed = 0.0
        self.duration = 0.0
        self.fault = 0
        self.last_seq = 0
        self.last_heartbeat = 0
        self.heartbeat_seen = time.monotonic()
        self.vacuum_kpa = 0.0
        self.was_holding = False
        self.cut_link_ms = 0
        self.holding_regs.setValues(self.robot + HR_OVERRIDE, [100])
        self.scan(0.0)  # the process image is complete before the first client connects

    def to_words(self, value):
        words = to_words(value)
        return words[::-1] if self.low_word_first else words

    def from_words(self, first, second):
        return from_words(second, first) if self.low_word_first else from_words(first, second)

    def hr(self, address):
        return self.holding_regs.getValues(address, 1)[0]

    def coil(self, address):
        return bool(self.coils.getValues(address, 1)[0])

    def scan(self, dt):
        self.scan_rig()
        self.scan_robot(dt)
        self.scan_tool(dt)
        self.publish()

    def scan_rig(self):
        injected = self.hr(RIG_FAULT)
        if injected:
            self.trip(injected)
            self.holding_regs.setValues(RIG_FAULT, [0])
        if self.hr(RIG_ESTOP):
            self.trip(FAULT_ESTOP)
        cut = self.hr(RIG_CUT_LINK_MS)
        if cut:
            self.cut_link_ms = cut
            self.holding_regs.setValues(RIG_CUT_LINK_MS, [0])

    def trip(self, code):
        if not self.fault:
            self.fault = code
        self.moving = False

    def scan_robot(self, dt):
        estop = bool(self.hr(RIG_ESTOP))
        if self.coil(self.robot + COIL_FAULT_RESET):
            if not estop:
                self.fault = 0
            self.coils.setValues(self.robot + COIL_FAULT_RESET, [0])
        halted = self.coil(self.robot + COIL_HALT) or self.fault or estop
        if halted:
            self.moving = False
        heartbeat = self.hr(self.robot + HR_HEARTBEAT)
        now = time.monotonic()
        if heartbeat != self.last_heartbeat:
            self.last_heartbeat = heartbeat
            self.heartbeat_seen = now
        seq = self.hr(self.robot + HR_MOVE_SEQ)
        if seq != self.last_seq:
            self.last_seq = seq
            self.input_regs.setValues(self.robot + IR_ACK_SEQ, [seq])
            if not halted:
                self.begin_move()
        if self.moving and now - self.heartbeat_seen > self.watchdog_s:
            self.trip(FAULT_WATCHDOG)
        if self.moving:
            self.elapsed += dt
            s = 1.0 if self.duration <= 0 else min(1.0, self.elapsed / self.duration)
            self.joints = [a + s * (b - a) for a, b in zip(self.start, self.target)]
            if s >= 1.0:
                self.moving = False
                self.joints = list(self.target)

    def begin_move(self):
        words = self.holding_regs.getValues(self.robot + HR_TARGET, 2 * len(self.joints))
        self.target = [self.from_words(words[2 * i], words[2 * i + 1]) for i in range(len(self.joints))]
        override = min(100, max(1, self.hr(self.robot + HR_OVERRIDE))) / 100.0
        wanted = self.hr(self.robot + HR_SEGMENT_MS) / 1000.0 / override
        distance = max(abs(b - a) for a, b in zip(self.joints, self.target))
        self.start = list(self.joints)
        self.duration = max(wanted, distance / self.max_speed)
        self.elapsed = 0.0
        self.moving = True
        self.heartbeat_seen = time.monotonic()

    def scan_tool(self, dt):
        supply_ok = not self.hr(RIG_SUPPLY_FAULT)
        on = self.coil(self.tool + COIL_TOOL_ON) and supply_ok
        part = bool(self.hr(RIG_PART_AT_TOOL))
        if self.hr(RIG_LOSE_PART):
            part = False
            self.holding_regs.setValues(RIG_LOSE_PART, [0])
        if on and part:
            goal = VACUUM_HELD_KPA
        elif on:
            goal = VACUUM_OPEN_KPA
        elif self.coil(self.tool + COIL_BLOW_OFF) and supply_ok:
            goal = BLOW_OFF_KPA
        else:
            goal = 0.0
        self.vacuum_kpa += (goal - self.vacuum_kpa) * min(1.0, dt / VACUUM_TIME_CONSTANT_S)
        holding = on and part and self.vacuum_kpa <= VACUUM_OK_KPA
        if self.was_holding and not on:
            part = False  # released: the part leaves the tool
        self.was_holding = holding
        self.holding_regs.setValues(RIG_PART_AT_TOOL, [int(part)])
        self.inputs.setValues(self.tool + DI_PART_PRESENT, [int(holding), int(supply_ok)])
        self.input_regs.setValues(self.tool + IR_VACUUM, [signed16(self.vacuum_kpa * 10)])

    def publish(self):
        in_position = not self.moving and all(
            to_words(a) == to_words(b) for a, b in zip(self.joints, self.target))
        estop = bool(self.hr(RIG_ESTOP))
        self.inputs.setValues(self.robot + DI_BUSY,
                              [int(self.moving), int(in_position), int(not estop), int(estop)])
        self.input_regs.setValues(self.robot + IR_FAULT, [self.fault])
        words = []
        for q in self.joints:
            words += self.to_words(q)
        self.input_regs.setValues(self.robot + IR_ACTUAL, words)


class Listener:
    """The Modbus TCP server, which can drop its link for a while as a pulled cable would."""

    def __init__(self, program, host, port):
        self.server = ModbusTcpServer(program.context, address=(host, port),
                                      allow_reuse_address=True)
        self.host = host
        self.port = port

    async def listen(self):
        loop = asyncio.get_running_loop()
        self.server.server = await loop.create_server(
            lambda: self.server.handler(self.server), self.host, self.port, reuse_address=True)
        self.port = self.server.server.sockets[0].getsockname()[1]

    async def cut(self, seconds):
        self.server.server.close()
        for handler in list(self.server.active_connections.values()):
            handler.transport.abort()
        self.server.active_connections.clear()
        await asyncio.sleep(seconds)
        await self.listen()


async def run(args):
    home = [float(v) for v in args.home.split(",")] if args.home else None
    program = PlcProgram(args.joints, home, args.max_speed, args.watchdog_ms / 1000.0,
                         args.robot_offset, args.tool_offset, args.word_order == "low_first")
    listener = Listener(program, args.host, args.port)
    await listener.listen()
    print(f"PLC emulator listening on {args.host}:{listener.port}", flush=True)

    done = asyncio.Event()
    loop = asyncio.get_running_loop()
    for sig in (signal.SIGTERM, signal.SIGINT):
        loop.add_signal_handler(sig, done.set)
    period = args.scan_ms / 1000.0
    last = time.monotonic()
    cuts = set()
    while not done.is_set():
        await asyncio.sleep(period)
        now = time.monotonic()
        program.scan(now - last)
        last = now
        if program.cut_link_ms:
            task = asyncio.create_task(listener.cut(program.cut_link_ms / 1000.0))
            cuts.add(task)
            task.add_done_callback(cuts.discard)
            program.cut_link_ms = 0


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--host", default="127.0.0.1", help="address to listen on (loopback)")
    parser.add_argument("--port", type=int, default=0, help="TCP port; 0 picks a free one")
    parser.add_argument("--joints", type=int, default=6, help="number of robot axes")
    parser.add_argument("--home", default="", help="start joints, comma separated (rad or m)")
    parser.add_argument("--max-speed", type=float, default=3.0,
                        help="largest joint speed of the axes (rad/s or m/s)")
    parser.add_argument("--watchdog-ms", type=float, default=500,
                        help="a motion stops (fault 4) when the heartbeat stalls this long")
    parser.add_argument("--robot-offset", type=int, default=0,
                        help="added to every robot address of the default map")
    parser.add_argument("--tool-offset", type=int, default=0,
                        help="added to every tool address of the default map")
    parser.add_argument("--word-order", choices=["high_first", "low_first"], default="high_first",
                        help="which register of a joint's pair holds the high 16 bits")
    parser.add_argument("--scan-ms", type=float, default=4, help="PLC cycle time")
    args = parser.parse_args()
    # pymodbus logs every exception answer (an illegal address) and every dropped client.
    logging.getLogger("pymodbus").setLevel(logging.CRITICAL)
    asyncio.run(run(args))


if __name__ == "__main__":
    main()
