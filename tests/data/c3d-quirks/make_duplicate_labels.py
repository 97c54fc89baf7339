#!/usr/bin/env python3
"""Writes duplicate_labels.c3d from the C3D specification (c3d.org, "The C3D File Format: A
Technical User Guide"), without gaitkin: a 512-byte header, one parameter block, then Intel
float point data. 8 points whose POINT:LABELS repeat and clash (see duplicate_labels.md),
3 frames (1 to 3) at 100 Hz, no analog. Point p (1-based) in frame f (0-based) is at
x = 100 p + f, y = -10 p, z = p + 0.5 f (mm), residual 0; point 3 in frame 1 is a gap
(residual -1, coordinates 0). Run: python3 tests/data/c3d-quirks/make_duplicate_labels.py"""
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))
LABELS = ["RANK", "PersonA:PELV", "RANK", "PersonB:PELV", "", "RANK_2", "LASI", "RANK"]
FRAMES = 3


def record(out, gid, name, body):
    # name length, group id (negative for a group), name, offset to the next record, body
    out += struct.pack("<bb", len(name), gid) + name.encode() + struct.pack("<h", 2 + len(body))
    out += body


def param(out, gid, name, typ, dims, data):
    # type (-1 char, 2 int16, 4 float), dimensions, data, an empty description
    record(out, gid, name, struct.pack("<bB", typ, len(dims)) + bytes(dims) + data + b"\0")


def main():
    width = 12
    p = bytearray(b"\x01\x50\x01\x54")  # first parameter block, 0x50, 1 block, Intel (84)
    record(p, -1, "POINT", b"\0")
    param(p, 1, "USED", 2, [], struct.pack("<h", len(LABELS)))
    param(p, 1, "SCALE", 4, [], struct.pack("<f", -0.1))
    param(p, 1, "RATE", 4, [], struct.pack("<f", 100.0))
    param(p, 1, "FRAMES", 2, [], struct.pack("<h", FRAMES))
    param(p, 1, "LABELS", -1, [width, len(LABELS)], b"".join(s.ljust(width).encode() for s in LABELS))
    param(p, 1, "UNITS", -1, [2], b"mm")
    record(p, -2, "ANALOG", b"\0")
    param(p, 2, "USED", 2, [], struct.pack("<h", 0))
    param(p, 2, "RATE", 4, [], struct.pack("<f", 100.0))
    p += b"\0\0"  # a record whose offset word is 0 ends the section
    p += bytes(-len(p) % 512)
    assert len(p) == 512
    header = bytearray(512)
    # word 1: parameter block 2, 0x50; points; analog values per frame; first and last frame;
    # maximum gap; scale (float); data start block; analog samples per frame; rate (float)
    struct.pack_into("<BBHHHHHfHHf", header, 0, 2, 0x50, len(LABELS), 0, 1, FRAMES, 0, -0.1, 3,
                     0, 100.0)
    data = bytearray()
    for f in range(FRAMES):
        for k in range(1, len(LABELS) + 1):
            if k == 3 and f == 1:
                data += struct.pack("<4f", 0.0, 0.0, 0.0, -1.0)
            else:
                data += struct.pack("<4f", 100.0 * k + f, -10.0 * k, k + 0.5 * f, 0.0)
    data += bytes(-len(data) % 512)
    with open(os.path.join(HERE, "duplicate_labels.c3d"), "wb") as out:
        out.write(bytes(header + p + data))


if __name__ == "__main__":
    main()
