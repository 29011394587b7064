"""Shizuku's particle output read with numpy only: one .vtp file (VTK XML PolyData, appended raw
binary data, zlib-compressed or not, as libraries/io/VtpWriter writes it) and a .pvd series.

No VTK Python module is needed, so this runs wherever numpy does (Debian: python3-numpy).
"""
import os
import re
import struct
import xml.etree.ElementTree as ET
import zlib

import numpy as np

_TYPES = {"Float64": "<f8", "Float32": "<f4", "Int64": "<i8", "Int32": "<i4", "UInt64": "<u8",
          "UInt32": "<u4", "Int16": "<i2", "UInt16": "<u2", "UInt8": "u1", "Int8": "i1"}


def _block(raw, offset, header, compressed):
    """Bytes of one appended array starting at `offset` (counted after the '_' marker)."""
    size = 8 if header == "UInt64" else 4
    code = "Q" if size == 8 else "I"
    if not compressed:
        (n,) = struct.unpack_from("<" + code, raw, offset)
        return raw[offset + size:offset + size + n]
    nblocks, _, _ = struct.unpack_from("<" + code * 3, raw, offset)
    sizes = struct.unpack_from("<" + code * nblocks, raw, offset + 3 * size)
    pos = offset + (3 + nblocks) * size
    out = []
    for s in sizes:
        out.append(zlib.decompress(raw[pos:pos + s]))
        pos += s
    return b"".join(out)


def _decode(attr, raw, header, compressed):
    data = _block(raw, int(attr["offset"]), header, compressed)
    if attr["type"] == "String":  # VTK writes each string followed by a NUL byte
        return [s.decode() for s in data.split(b"\0")[:-1]]
    values = np.frombuffer(data, dtype=_TYPES[attr["type"]])
    nc = int(attr.get("NumberOfComponents", "1"))
    return values.reshape(-1, nc) if nc > 1 else values


def _sections(path):
    with open(path, "rb") as f:
        data = f.read()
    try:
        start = data.index(b"<AppendedData")
    except ValueError:
        raise ValueError(f"{path}: no appended data (Shizuku writes appended raw binary .vtp files)") from None
    head = data[:start].decode()
    raw = data[data.index(b"_", start) + 1:]
    header = re.search(r'header_type="(\w+)"', head)
    return head, raw, header.group(1) if header else "UInt32", "compressor=" in head


def _arrays(head, raw, header, compressed, section):
    """{name: values} of the DataArrays inside one XML section (PointData, FieldData, Points)."""
    out = {}
    for body in re.findall(r"<%s[^>]*>(.*?)</%s>" % (section, section), head, re.S):
        for tag in re.findall(r"<(?:Data)?Array\b[^>]*>", body):  # strings are <Array type="String">
            attr = dict(re.findall(r'(\w+)="([^"]*)"', tag))
            out[attr.get("Name", "")] = _decode(attr, raw, header, compressed)
    return out


def readVtp(path):
    """(time, {name: array}) of one particle file: "Points" holds the (n, 3) positions, every
    point array follows with (n,) or (n, 3) values."""
    head, raw, header, compressed = _sections(path)
    arrays = {"Points": next(iter(_arrays(head, raw, header, compressed, "Points").values()))}
    arrays.update(_arrays(head, raw, header, compressed, "PointData"))
    time = readFieldData(path).get("TimeValue", [float("nan")])[0]
    return float(time), arrays


def readFieldData(path):
    """The file's field data: TimeValue, MaterialNames (index = Material value) and FieldUnits
    ("Name [unit]" per point array), as VtpWriter writes them."""
    head, raw, header, compressed = _sections(path)
    return _arrays(head, raw, header, compressed, "FieldData")


def units(path):
    """{point array name: unit} from the file's FieldUnits ("" for a dimensionless array)."""
    out = {}
    for entry in readFieldData(path).get("FieldUnits", []):
        name, _, unit = entry.partition(" [")
        out[name] = unit.rstrip("]")
    return out


def readPvd(path):
    """[(time, vtp path)] of a .pvd series, in time order."""
    root = ET.parse(path).getroot()
    folder = os.path.dirname(path)
    out = [(float(d.get("timestep")), os.path.join(folder, d.get("file"))) for d in root.iter("DataSet")]
    return sorted(out)
