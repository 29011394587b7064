"""A case directory's output as one object: the VTK/<case>.pvd series, the checkpoint and the
postProcessing/ CSV files."""
import glob
import os

from .checkpoint import readCheckpoint
from .table import readCsv
from .vtk import readFieldData, readPvd, readVtp


class Case:
    """Case("run/shockTube/sod"): times, frame(i) -> (time, arrays), checkpoint(), csv(relpath)."""

    def __init__(self, directory, pvd=None):
        self.directory = directory
        if pvd is None:
            found = sorted(glob.glob(os.path.join(directory, "VTK", "*.pvd")))
            if not found:
                raise FileNotFoundError(f"{directory}: no VTK/*.pvd (has the case been run?)")
            pvd = found[0]
        self.pvd = pvd
        self.series = readPvd(pvd)

    @property
    def times(self):
        return [t for t, _ in self.series]

    def frame(self, index=-1):
        """(time, {name: array}) of one output, the last by default."""
        return readVtp(self.series[index][1])

    def fieldData(self, index=-1):
        return readFieldData(self.series[index][1])

    def checkpoint(self, name="latest.chk"):
        return readCheckpoint(os.path.join(self.directory, "checkpoint", name))

    def csvFiles(self):
        """Paths of every CSV under postProcessing/, relative to it."""
        root = os.path.join(self.directory, "postProcessing")
        return sorted(os.path.relpath(p, root) for p in glob.glob(os.path.join(root, "**", "*.csv"), recursive=True))

    def csv(self, relative):
        """{column: array} of postProcessing/<relative>."""
        return readCsv(os.path.join(self.directory, "postProcessing", relative))
