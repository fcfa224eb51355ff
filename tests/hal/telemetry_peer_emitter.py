#!/usr/bin/python3
"""A star sensor's telemetry written without StarBench: the "peer-format" of
tests/data/telemetry/peer-format.json, framed, escaped and checked here by hand, sent over
a serial port with pyserial (Debian's python3-serial). Among the good frames it sends a
frame with a broken CRC, one cut short, one with a flipped bit, one whose length byte is
out of range, one whose sync byte is lost, and garbage between frames. It prints what it
sent as JSON: the good frames, the bad ones by reason, and the byte count.

usage: telemetry_peer_emitter.py SERIAL_DEVICE [SEED]
"""
import json
import math
import random
import struct
import sys

import serial

SYNC = 0x7E
ESCAPE = 0x7D
ESCAPE_XOR = 0x20


def crc16_modbus(data):
    crc = 0xFFFF
    for byte in data:
        crc ^= byte
        for _ in range(8):
            crc = (crc >> 1) ^ 0xA001 if crc & 1 else crc >> 1
    return crc


def escape(frame):
    out = bytearray([frame[0]])
    for byte in frame[1:]:
        if byte in (SYNC, ESCAPE):
            out += bytes([ESCAPE, byte ^ ESCAPE_XOR])
        else:
            out.append(byte)
    return bytes(out)


def body(sequence, rng):
    """One frame before escaping, and what a reader should find in it."""
    angle = 0.05 * sequence
    axis = (0.2, -0.7, 0.4)
    norm = math.sqrt(sum(a * a for a in axis))
    s = math.sin(angle / 2) / norm
    q_xyzw = [axis[0] * s, axis[1] * s, axis[2] * s, math.cos(angle / 2)]
    stars = []
    for _ in range(rng.randint(0, 6)):
        # values on the format's grid (0.05 px, 0.001 mag) so a reader can match them exactly
        x = 512 + rng.randint(-9000, 9000) * 0.05
        y = 512 + rng.randint(-9000, 9000) * 0.05
        mag = rng.randint(0, 9000) * 0.001
        stars.append([x, y, mag])
    seconds = 5000 + sequence // 10
    subseconds = (sequence % 10) * 6553 + (0x7D if sequence % 3 == 0 else 0x7E)  # bytes that need escaping
    used = min(len(stars), 15)
    flags = 1 | (used << 4)
    payload = struct.pack("<BBIH4fHB", 0x21, flags, seconds, subseconds, *q_xyzw, sequence, len(stars))
    for x, y, mag in stars:
        payload += struct.pack("<hhH", round((x - 512) / 0.05), round((y - 512) / 0.05), round(mag / 0.001))
    length = len(payload) + 2  # the length byte counts the payload and the CRC
    frame = bytearray([SYNC, length]) + payload
    frame += struct.pack("<H", crc16_modbus(frame[1:]))
    seen = {"sequence": sequence, "seconds": seconds, "subseconds": subseconds,
            "q_xyzw": [struct.unpack("<f", struct.pack("<f", v))[0] for v in q_xyzw],
            "stars": stars, "used": used}
    return bytes(frame), seen


def main():
    device = sys.argv[1]
    rng = random.Random(int(sys.argv[2]) if len(sys.argv) > 2 else 15)
    port = serial.Serial(device, baudrate=115200, bytesize=8, parity="N", stopbits=1, timeout=1)
    good, bad = [], {"check": 0, "truncated": 0, "length": 0}
    lost = 0
    stream = bytearray()
    for sequence in range(60):
        frame, seen = body(sequence, rng)
        kind = sequence % 12
        if kind == 3:  # the CRC broken
            frame = frame[:-1] + bytes([frame[-1] ^ 0x5A])
            stream += escape(frame)
            bad["check"] += 1
        elif kind == 5:  # cut short: the next frame's sync ends it
            stream += escape(frame)[: len(frame) // 2]
            bad["truncated"] += 1
        elif kind == 7:  # one bit flipped in the quaternion on the way
            flipped = bytearray(frame)
            flipped[14] ^= 0x10
            stream += escape(bytes(flipped))
            bad["check"] += 1
        elif kind == 9:  # the length byte out of range
            stream += escape(bytes([SYNC, 0xF0]) + frame[2:])
            bad["length"] += 1
        elif kind == 11:  # the sync byte lost: the frame is never seen
            stream += bytes([0x00]) + escape(frame)[1:]
            lost += 1
        else:
            stream += escape(frame)
            good.append(seen)
        if sequence % 4 == 1 and kind != 5:  # garbage between frames, free of the sync byte
            stream += bytes(rng.choice([b for b in range(256) if b != SYNC]) for _ in range(rng.randint(1, 20)))
    # Written in pieces of odd sizes, as a UART would deliver them.
    at = 0
    while at < len(stream):
        n = rng.randint(1, 50)
        port.write(stream[at:at + n])
        at += n
    port.flush()
    port.close()
    json.dump({"good": good, "bad": bad, "lost": lost, "bytes": len(stream)}, sys.stdout)
    sys.stdout.write("\n")


if __name__ == "__main__":
    main()
