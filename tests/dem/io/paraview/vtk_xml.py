"""Reads the VTK XML files chute writes (raw appended data, UInt64 headers, little endian;
docs/dem/output-and-export.md §1-3): {"point": {name: [tuples]}, "cell": {...}, "comment": str}.
Python standard library only, for the ParaView script test (no ParaView needed)."""

import re
import struct

FORMATS = {"Float64": "d", "Float32": "f", "Int32": "i", "UInt32": "I", "Int64": "q",
           "UInt64": "Q", "UInt8": "B"}


def read(path):
    data = open(path, "rb").read()
    start = data.index(b"<AppendedData")
    base = data.index(b"_", start) + 1
    header = data[:start].decode("utf-8")
    comment = re.search(r"<!--(.*?)-->", header, re.S)
    result = {"point": {}, "cell": {}, "comment": comment.group(1) if comment else ""}
    for section, kind in (("PointData", "point"), ("CellData", "cell")):
        block = re.search(r"<%s[^>]*>(.*?)</%s>" % (section, section), header, re.S)
        if not block:
            continue
        for attrs in re.findall(r"<DataArray([^>]*)/>", block.group(1)):
            a = dict(re.findall(r'(\w+)="([^"]*)"', attrs))
            at = base + int(a["offset"])
            nbytes = struct.unpack_from("<Q", data, at)[0]
            code = FORMATS[a["type"]]
            values = struct.unpack_from("<%d%s" % (nbytes // struct.calcsize(code), code), data,
                                        at + 8)
            width = int(a.get("NumberOfComponents", "1"))
            result[kind][a["Name"]] = [values[i:i + width] for i in range(0, len(values), width)]
    return result


def pvd_entries(path):
    """[(time, file)] of a ParaView collection, files as written (relative to the .pvd)."""
    text = open(path, encoding="utf-8").read()
    return [(float(t), f) for t, f in
            re.findall(r'<DataSet timestep="([^"]+)"[^>]*file="([^"]+)"', text)]
