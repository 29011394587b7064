"""The header of a Shizuku checkpoint (checkpoint/latest.chk; format in
libraries/simulation/Checkpoint.cpp): what state a restart would continue from, without reading
the particle data."""
import struct

MAGIC = b"SHZKCKPT"


def readCheckpoint(path):
    """{version, dim, particles, steps, time, nextWrite, nextCheckpoint, outputIndex,
    initialTotals: {mass, momentum, kinetic, internal, potential}, integratorState: [...],
    fields: {name: components}} of one checkpoint file. Raises ValueError for a file that is not
    a checkpoint or is cut short."""
    with open(path, "rb") as f:
        data = f.read()
    pos = 0

    def take(fmt):
        nonlocal pos
        size = struct.calcsize("<" + fmt)
        if pos + size > len(data):
            raise ValueError(f"{path}: truncated checkpoint header ({len(data)} bytes)")
        values = struct.unpack_from("<" + fmt, data, pos)
        pos += size
        return values if len(values) > 1 else values[0]

    if data[:8] != MAGIC:
        raise ValueError(f'{path}: not a Shizuku checkpoint (expected the magic "SHZKCKPT")')
    pos = 8
    out = {"version": take("I"), "dim": take("I"), "particles": take("Q"), "steps": take("Q"),
           "time": take("d"), "nextWrite": take("d"), "nextCheckpoint": take("d"), "outputIndex": take("q")}
    mass, px, py, pz, kinetic, internal, potential = take("7d")
    out["initialTotals"] = {"mass": mass, "momentum": (px, py, pz), "kinetic": kinetic,
                            "internal": internal, "potential": potential}
    count = take("I") if out["version"] >= 2 else 0
    out["integratorState"] = [take("d") for _ in range(count)]
    fields = {}
    for _ in range(take("I")):
        components, length = take("I"), take("I")
        if pos + length > len(data):
            raise ValueError(f"{path}: truncated checkpoint field table")
        fields[data[pos:pos + length].decode()] = components
        pos += length
    out["fields"] = fields
    return out
