#!/usr/bin/env python3
"""Where and when a cut's bonds broke: histograms of a cracks VTP frame (tbm cut
--vtk-every-mm writes DIR/vtk/cracks_*.vtp; the last one holds every broken bond) by
depth z, across y, along x (mm) and by time (ms). Standard library only.

    python3 cracks.py runs/pb/cracks.vtp
"""
import array, collections, re, struct, sys


def read_vtp(path):
    data = open(path, "rb").read()
    head, _, rest = data.partition(b'<AppendedData encoding="raw">')
    blob = rest[rest.index(b"_") + 1:]
    arrays = {}
    for m in re.finditer(rb'<DataArray type="(\w+)" Name="(\w+)"(?: NumberOfComponents="(\d+)")?[^>]*offset="(\d+)"', head):
        kind, name, components, offset = m.group(1).decode(), m.group(2).decode(), int(m.group(3) or 1), int(m.group(4))
        size = struct.unpack("<Q", blob[offset:offset + 8])[0]
        values = array.array({"Float64": "d", "UInt64": "Q", "UInt32": "I", "UInt8": "B", "Int32": "i"}[kind])
        values.frombytes(blob[offset + 8:offset + 8 + size])
        arrays[name] = [tuple(values[i:i + components]) for i in range(0, len(values), components)] if components > 1 else values
    return arrays


def histogram(values, low, step, bins):
    counts = collections.Counter(min(bins - 1, max(0, int((v - low) // step))) for v in values)
    return " ".join(f"{low + k * step:g}:{counts.get(k, 0)}" for k in range(bins))


a = read_vtp(sys.argv[1])
points = [(x * 1e3, y * 1e3, z * 1e3) for x, y, z in a["Points"]]
print(f"{len(points)} broken bonds ({sum(1 for m in a['mode'] if m == 1)} in tension)")
print("z mm (bin start:count) ", histogram([p[2] for p in points], -240, 10, 25))
print("y mm                   ", histogram([p[1] for p in points], 0, 30, 20))
print("x mm                   ", histogram([p[0] for p in points], -10, 10, 13))
print("t ms                   ", histogram([t * 1e3 for t in a["time"]], 0, 2, 20))
