#!/usr/bin/env python3
"""Forges a chute DEM checkpoint (docs/dem/checkpoint.md): one field of a serial run's rank block
is set to VALUE and the frame's length and FNV-1a 64 checksum are rewritten, so the file passes
every frame check and only the validation of the restored state can refuse it.

usage: forge_checkpoint.py GOOD.bin FORGED.bin FIELD VALUE
FIELD: radius | mass | position (x of particle 0) | species | duplicate_id | count | time
"""
import struct
import sys


FIELDS = ("radius", "mass", "position", "species", "duplicate_id", "count", "time")


def forge(data, field, value):
    """The checkpoint `data` (bytes) with FIELD set to VALUE and its frame made whole again."""
    frame, payload = data[:40], bytearray(data[40:])
    size = len(payload)
    # The payload ends with [block count = 1][block size B][B bytes of the block].
    block = next(size - b for b in range(32, size - 16)
                 if struct.unpack_from("<Q", payload, size - b - 8)[0] == b
                 and struct.unpack_from("<Q", payload, size - b - 16)[0] == 1)
    n = struct.unpack_from("<Q", payload, block + 24)[0]
    # Block: mass out, 2 contact counts, n, id[n] (8 B), species[n] (4 B), radius[n], mass[n],
    # position[n] (24 B), ...
    ids, species, radius = block + 32, block + 32 + 8 * n, block + 32 + 12 * n
    mass, position = block + 32 + 20 * n, block + 32 + 28 * n
    if field == "species":
        struct.pack_into("<I", payload, species, int(value))
    elif field == "duplicate_id":
        struct.pack_into("<Q", payload, ids + 8, struct.unpack_from("<Q", payload, ids)[0])
    elif field == "count":
        struct.pack_into("<Q", payload, block + 24, int(value))
    elif field == "time":
        # The first double after the fingerprint equal to the run's time, followed by its step.
        t = float(value)
        at = next(k for k in range(0, size - 16)
                  if struct.unpack_from("<d", payload, k)[0] > 0
                  and abs(struct.unpack_from("<d", payload, k)[0] - t) < 2e-5)
        struct.pack_into("<d", payload, at, -struct.unpack_from("<d", payload, at)[0])
    else:
        at = {"radius": radius, "mass": mass, "position": position}[field]
        struct.pack_into("<d", payload, at, float(value))
    h = 0xCBF29CE484222325
    for c in payload:
        h = ((h ^ c) * 0x100000001B3) & 0xFFFFFFFFFFFFFFFF
    version = struct.unpack_from("<I", frame, 16)[0]
    return frame[:16] + struct.pack("<IIQQ", version, 0, len(payload), h) + bytes(payload)


if __name__ == "__main__":
    src, dst, field_, value_ = sys.argv[1:5]
    with open(src, "rb") as f_in:
        forged = forge(f_in.read(), field_, value_)
    with open(dst, "wb") as f_out:
        f_out.write(forged)
