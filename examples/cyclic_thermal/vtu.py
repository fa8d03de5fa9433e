"""Reads the particle fields of Frost's VTU output (deal.II's zlib-compressed binary XML) with the
standard library and numpy only, so that the plot scripts need no VTK."""
import base64
import os
import re
import struct
import xml.etree.ElementTree as ET
import zlib

import numpy as np

TYPES = {"Float32": np.float32, "Float64": np.float64, "Int32": np.int32, "UInt8": np.uint8}


def _decode(text, dtype):
    text = "".join(text.split())
    first = base64.b64decode(text[:8])
    n_blocks = struct.unpack("<I", first[:4])[0]
    header_bytes = 4 * (3 + n_blocks)
    header_chars = 4 * ((header_bytes + 2) // 3)
    header = struct.unpack("<%dI" % (3 + n_blocks), base64.b64decode(text[:header_chars]))
    data = base64.b64decode(text[header_chars:])
    out, pos = [], 0
    for size in header[3:]:
        out.append(zlib.decompress(data[pos:pos + size]))
        pos += size
    return np.frombuffer(b"".join(out), dtype=dtype)


def read_piece(path):
    """Points (n x 3) and a dict of point fields of one .vtu piece."""
    root = ET.parse(path).getroot()
    piece = root.find("UnstructuredGrid/Piece")
    points = piece.find("Points/DataArray")
    xyz = _decode(points.text, TYPES[points.get("type")]).reshape(-1, 3)
    fields = {}
    for array in piece.find("PointData"):
        name = array.get("Name")
        values = _decode(array.text, TYPES[array.get("type")])
        n = int(array.get("NumberOfComponents", "1"))
        fields[name] = values.reshape(-1, n) if n > 1 else values
    return xyz, fields


def records(pvd):
    """(time, .pvtu file) of a .pvd collection."""
    text = open(pvd).read()
    return [(float(t), f) for t, f in re.findall(r'timestep="([^"]+)"[^>]*file="([^"]+)"', text)]


def read_particles(directory, time):
    """Particle positions and fields of the output nearest to @p time (all pieces); the time it
    has."""
    recs = records(os.path.join(directory, "particles.pvd"))
    t, pvtu = min(recs, key=lambda r: abs(r[0] - time))
    pieces = re.findall(r'Source="([^"]+)"', open(os.path.join(directory, pvtu)).read())
    xyz, fields = [], {}
    for p in pieces:
        x, f = read_piece(os.path.join(directory, p))
        xyz.append(x)
        for k, v in f.items():
            fields.setdefault(k, []).append(v)
    return t, np.concatenate(xyz), {k: np.concatenate(v) for k, v in fields.items()}
