#!/usr/bin/env python3
"""Writes the C3D files of tests/data/c3d-quirks, byte by byte from the C3D specification
("The C3D File Format User Guide", c3d.org: header words, parameter records, float data),
without gaitkin's writer, each showing one quirk of files vendors write (issue 14).

Run from anywhere: python3 make_quirks.py  (writes next to this script; standard library only).

Values, so a test can check them by hand: point p (0-based) in frame index f is
    (100 p + f + 0.5, 200 + p - 0.25 f, 1000 + 10 f)  mm,
analog channel c in sample s (0-based over the trial) is 0.5 (c + 1) + 0.001 s  (SCALE 1,
OFFSET 0, GEN_SCALE 1). A gap is written as (0, 0, 0) with residual -1.
"""
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))


def point_value(p, f):
    return (100.0 * p + f + 0.5, 200.0 + p - 0.25 * f, 1000.0 + 10.0 * f)


def analog_value(c, s):
    return 0.5 * (c + 1) + 0.001 * s


def char_param(gid, name, strings, width=None):
    if isinstance(strings, str):
        data = strings.encode()
        return (gid, name, -1, [len(data)], data)
    width = width or max([1] + [len(s) for s in strings])
    data = b"".join(s.encode().ljust(width) for s in strings)
    return (gid, name, -1, [width, len(strings)], data)


def int_param(gid, name, values, dims=None):
    return (gid, name, 2, dims if dims is not None else ([] if len(values) == 1 else [len(values)]),
            b"".join(struct.pack("<h", v) for v in values))


def float_param(gid, name, values, dims=None):
    return (gid, name, 4, dims if dims is not None else ([] if len(values) == 1 else [len(values)]),
            b"".join(struct.pack("<f", v) for v in values))


def records(groups, params, bad_offset_for=None, description=""):
    """The parameter records: groups [(id, name)], params [(gid, name, type, dims, data)]."""
    out = []
    items = [("g", g) for g in groups] + [("p", p) for p in params]
    for k, (kind, item) in enumerate(items):
        last = k == len(items) - 1
        if kind == "g":
            gid, name = item
            desc = description.encode()
            body = bytes([len(desc)]) + desc
            head = struct.pack("<bb", len(name), -gid) + name.encode()
        else:
            gid, name, typ, dims, data = item
            desc = description.encode()
            body = struct.pack("<bB", typ, len(dims)) + bytes(dims) + data + bytes([len(desc)]) + desc
            head = struct.pack("<bb", len(name), gid) + name.encode()
        offset = 0 if last else 2 + len(body)
        if kind == "p" and bad_offset_for == (item[0], item[1]):
            offset = 0x7FFF  # points far outside the parameter section
        out.append(head + struct.pack("<h", offset) + body)
    return b"".join(out)


def c3d(points, frames, labels, rate=100.0, analog_channels=0, analog_rate=None, spf=None,
        extra_params=(), extra_groups=(), residual=None, value=None, angles=(),
        header_points=None, header_analog=None, header_data_block=None, blocks_byte=None,
        point_frames=None, bad_offset_for=None, description="", first=1):
    """A complete Intel float C3D file as bytes."""
    residual = residual or (lambda p, f: 0.0)
    value = value or point_value
    if analog_channels:
        spf = spf or int(round(analog_rate / rate))
    else:
        spf = spf or 1
    groups = [(1, "POINT"), (2, "ANALOG")] + list(extra_groups)
    params = [
        int_param(1, "USED", [points]),
        int_param(1, "FRAMES", [point_frames if point_frames is not None else frames]),
        int_param(1, "DATA_START", [0]),  # patched below
        float_param(1, "SCALE", [-1.0]),
        float_param(1, "RATE", [rate]),
        char_param(1, "UNITS", "mm"),
        char_param(1, "X_SCREEN", "+X"),
        char_param(1, "Y_SCREEN", "+Z"),
    ]
    if points:
        params.append(char_param(1, "LABELS", labels, 4 if all(len(l) <= 4 for l in labels) else None))
    if angles:
        params.append(char_param(1, "ANGLES", list(angles)))
    params += [int_param(2, "USED", [analog_channels]),
               float_param(2, "RATE", [analog_rate if analog_rate else rate * spf])]
    if analog_channels:
        params += [char_param(2, "LABELS", ["CH%d" % (c + 1) for c in range(analog_channels)]),
                   float_param(2, "SCALE", [1.0] * analog_channels),
                   int_param(2, "OFFSET", [0] * analog_channels),
                   float_param(2, "GEN_SCALE", [1.0]),
                   char_param(2, "UNITS", ["V"] * analog_channels)]
    params += list(extra_params)
    body = records(groups, params, bad_offset_for, description)
    section = bytes([1, 0x50, 0, 84]) + body
    nblocks = (len(section) + 511) // 512
    data_block = 2 + nblocks
    # patch POINT:DATA_START (the third parameter: find it by its name)
    key = struct.pack("<bb", 10, 1) + b"DATA_START"
    at = section.index(key) + len(key) + 2 + 2  # offset word, type, ndims
    section = section[:at] + struct.pack("<h", data_block) + section[at + 2:]
    section = bytearray(section.ljust(nblocks * 512, b"\0"))
    section[2] = nblocks if blocks_byte is None else blocks_byte

    header = bytearray(512)
    header[0] = 2
    header[1] = 0x50
    struct.pack_into("<H", header, 2, points if header_points is None else header_points)
    struct.pack_into("<H", header, 4,
                     analog_channels * spf if header_analog is None else header_analog)
    struct.pack_into("<H", header, 6, first)
    struct.pack_into("<H", header, 8, first + frames - 1)
    struct.pack_into("<f", header, 12, -1.0)
    struct.pack_into("<H", header, 16, data_block if header_data_block is None else header_data_block)
    struct.pack_into("<H", header, 18, spf)
    struct.pack_into("<f", header, 20, rate)

    data = bytearray()
    for f in range(frames):
        for p in range(points):
            r = residual(p, f)
            if isinstance(r, bytes):
                data += struct.pack("<fff", *value(p, f)) + r
            elif r < 0:
                data += struct.pack("<ffff", 0.0, 0.0, 0.0, -1.0)
            else:
                data += struct.pack("<ffff", *value(p, f), r)
        for s in range(spf):
            for c in range(analog_channels):
                data += struct.pack("<f", analog_value(c, f * spf + s))
    data = bytes(data).ljust((len(data) + 511) // 512 * 512, b"\0")
    return bytes(header) + bytes(section) + data


def write(name, data):
    with open(os.path.join(HERE, name), "wb") as out:
        out.write(data)


def main():
    # 1. Residual words written as raw bytes: large positive floats (1.7e38) are measured
    #    samples; point 1 has a real gap (residual -1) in frame 2.
    write("large_residual.c3d", c3d(
        2, 4, ["A", "B"],
        residual=lambda p, f: struct.pack("<f", 1.7e38) if p == 0 else (-1.0 if f == 2 else 2.0)))
    # 2. A parameter section longer than its header's block count (it says 1 block of 3).
    long = "a description long enough to make the parameter records fill several blocks"
    write("params_undercounted.c3d", c3d(2, 3, ["A", "B"], description=long, blocks_byte=1))
    # 3. A parameter section header that says 0 blocks.
    write("params_zero_blocks.c3d", c3d(2, 3, ["A", "B"], blocks_byte=0))
    # 4. POINT:UNITS's offset word points far outside the section: the next record follows it.
    write("param_bad_offset.c3d", c3d(2, 3, ["A", "B"], bad_offset_for=(1, "UNITS")))
    # 5. Header words that disagree with the parameters: word 2 says 1 point (POINT:USED 2),
    #    word 3 says 5 analog values per frame (ANALOG:USED 2 x 2 samples), word 9 points
    #    inside the parameter section (POINT:DATA_START is right).
    write("header_disagrees.c3d", c3d(2, 3, ["A", "B"], analog_channels=2, analog_rate=200.0,
                                      header_points=1, header_analog=5, header_data_block=2))
    # 6. Analog only (an EMG system): no points, POINT:FRAMES 199, 2 channels at 1000 Hz.
    write("analog_only.c3d", c3d(0, 199, [], analog_channels=2, analog_rate=1000.0))
    # 7. 1000 Hz analog with 60 Hz points: 16 samples per frame in header word 10, ANALOG:RATE
    #    1000 (not 60 x 16); a vendor group that a conversion must keep.
    write("analog_rate_not_multiple.c3d", c3d(
        1, 3, ["A"], rate=60.0, analog_channels=1, analog_rate=1000.0, spf=16,
        extra_groups=[(3, "VENDOR")], extra_params=[char_param(3, "NOTE", "kept")]))
    # 8. Zero coordinates with a valid residual: marker A at (0, 0, 0) in frame 1, the angle
    #    LKneeAngles (listed in POINT:ANGLES) at (0, 0, 0) in frame 0.
    write("zero_samples.c3d", c3d(
        2, 3, ["A", "LKneeAngles"], angles=["LKneeAngles"],
        value=lambda p, f: (0.0, 0.0, 0.0) if (p, f) in ((0, 1), (1, 0)) else point_value(p, f)))
    # Duplicate and empty labels: duplicate_labels.c3d, made by make_duplicate_labels.py.


if __name__ == "__main__":
    main()
