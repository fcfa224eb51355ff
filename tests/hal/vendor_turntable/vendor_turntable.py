"""A two-axis turntable controller with a register layout of its own, served over Modbus
TCP with pymodbus (Debian's python3-pymodbus) on 127.0.0.1: a peer written from its
"manual" below, with no StarBench code, so that StarBench's register maps are tried on a
device they were not made from.

The manual (addresses 0-based, 32-bit values low word first, "CDAB"):
  holding 100      command word: 1 move to the targets, 2 stop, 3 emergency stop, 4 home,
                   5 reset (clears a fault). The controller takes one command per 30 ms
                   cycle and then writes 0 back; a command written over one it has not
                   taken yet replaces it.
  holding 110-111  azimuth target, s32, 1e-4 deg
  holding 112-113  elevation target, s32, 1e-4 deg
  holding 120      azimuth speed, u16, 0.01 deg/s      holding 121  elevation speed
  input 0-1        azimuth position, s32, 1e-4 deg     input 2-3    elevation position
  input 10         status: bit 0 azimuth moving, bit 1 elevation moving, bit 2 NOT ready
                   (1 while moving or faulted), bit 3 fault, bit 4 emergency stop, bit 7 homed
  input 11         error code: 1 emergency stop, 2 azimuth limit, 3 elevation limit,
                   9 drive warning (self-clearing class: a reset may be sent at once)
  input 12         heartbeat: +1 every 10 ms cycle (u16, wraps)
  No limit registers: the travel is +-25 deg azimuth, +-20 deg elevation; a target
  beyond it latches error 2 or 3 instead of moving.

usage: vendor_turntable.py        prints "serving vendor-turntable on 127.0.0.1:PORT"
Ends by itself after 600 s, or on SIGTERM.
"""
import asyncio
import signal
import socket
import sys

from pymodbus.datastore import ModbusSequentialDataBlock, ModbusServerContext, ModbusSlaveContext
from pymodbus.server import StartAsyncTcpServer

CYCLE_S = 0.010
COMMAND_EVERY = 3  # cycles: one command taken per 30 ms
LIMITS = {"az": 25.0, "el": 20.0}


def s32_words(value):
    raw = int(round(value)) & 0xFFFFFFFF
    return [raw & 0xFFFF, raw >> 16]  # CDAB: low word first


def s32_value(words):
    raw = words[0] | (words[1] << 16)
    return raw - (1 << 32) if raw & 0x80000000 else raw


class Controller:
    def __init__(self, store):
        self.store = store
        self.pos = {"az": 0.0, "el": 0.0}
        self.goal = {"az": 0.0, "el": 0.0}
        self.error = 0
        self.homed = False
        self.beat = 0
        self.cycle = 0
        self.hr(120, [500, 500])  # 5 deg/s each

    def hr(self, address, values=None):
        if values is None:
            return self.store.getValues(3, address, 1)[0]
        self.store.setValues(3, address, values)

    def take_command(self):
        command = self.hr(100)
        if command == 0:
            return
        self.hr(100, [0])
        if command == 1 and self.error == 0:
            for axis, address in (("az", 110), ("el", 112)):
                target = s32_value(self.store.getValues(3, address, 2)) * 1e-4
                if abs(target) > LIMITS[axis]:
                    self.error = 2 if axis == "az" else 3
                    self.goal = dict(self.pos)
                    return
            self.goal = {"az": s32_value(self.store.getValues(3, 110, 2)) * 1e-4,
                         "el": s32_value(self.store.getValues(3, 112, 2)) * 1e-4}
        elif command == 2:
            self.goal = dict(self.pos)
        elif command == 3:
            self.goal = dict(self.pos)
            self.error = 1
        elif command == 4 and self.error == 0:
            self.goal = {"az": 0.0, "el": 0.0}
            self.homed = True
        elif command == 5:
            self.error = 0

    def step(self):
        self.cycle += 1
        if self.cycle % COMMAND_EVERY == 0:
            self.take_command()
        speeds = {"az": self.hr(120) * 0.01, "el": self.hr(121) * 0.01}
        moving = {}
        for axis in ("az", "el"):
            delta = self.goal[axis] - self.pos[axis]
            step = speeds[axis] * CYCLE_S
            moving[axis] = abs(delta) > 1e-9
            self.pos[axis] = self.goal[axis] if abs(delta) <= step else self.pos[axis] + step * (1 if delta > 0 else -1)
        status = (moving["az"] << 0) | (moving["el"] << 1) | ((moving["az"] or moving["el"] or self.error != 0) << 2)
        status |= (self.error != 0) << 3 | (self.error == 1) << 4 | self.homed << 7
        self.beat = (self.beat + 1) & 0xFFFF
        self.store.setValues(4, 0, s32_words(self.pos["az"] * 1e4) + s32_words(self.pos["el"] * 1e4))
        self.store.setValues(4, 10, [status, self.error, self.beat])


async def main():
    probe = socket.socket()
    probe.bind(("127.0.0.1", 0))
    port = probe.getsockname()[1]
    probe.close()
    store = ModbusSlaveContext(hr=ModbusSequentialDataBlock(0, [0] * 200),
                               ir=ModbusSequentialDataBlock(0, [0] * 200), zero_mode=True)
    controller = Controller(store)
    context = ModbusServerContext(slaves={1: store}, single=False)
    server = await StartAsyncTcpServer(context=context, address=("127.0.0.1", port), defer_start=True)
    stop = asyncio.Event()
    loop = asyncio.get_running_loop()
    loop.add_signal_handler(signal.SIGTERM, stop.set)

    async def run_controller():
        while not stop.is_set():
            controller.step()
            await asyncio.sleep(CYCLE_S)

    serving = asyncio.ensure_future(server.serve_forever())
    ticking = asyncio.ensure_future(run_controller())
    await asyncio.sleep(0.2)
    print(f"serving vendor-turntable on 127.0.0.1:{port}", flush=True)
    try:
        await asyncio.wait_for(stop.wait(), timeout=600.0)
    except asyncio.TimeoutError:
        pass
    ticking.cancel()
    await server.shutdown()
    serving.cancel()


if __name__ == "__main__":
    asyncio.run(main())
    sys.exit(0)
