# Does ParaView read what asphalt-dem writes? Run by tests/app/paraview_test.cpp through
# pvbatch (Debian's paraview and python3-paraview; the test is skipped without them):
#   pvbatch paraview_read_check.py /full/path/NAME.xdmf GRID=COUNT@STEP ...
# Reads NAME.xdmf with ParaView's Xdmf3 reader at every time step and prints one line per
# step and grid: "step-index grid points cells point-arrays cell-arrays". Each GRID=COUNT@K
# asks that grid GRID of the K-th time step (0-based) has COUNT cells; exits 1 on a mismatch
# or when a grid has no points.
import sys

from paraview import servermanager
from paraview.simple import Xdmf3ReaderS

GRIDS = ("balls", "bonds", "contacts", "walls", "broken")


def main(path, wanted):
    reader = Xdmf3ReaderS(FileName=[path])
    reader.UpdatePipelineInformation()
    problems = []
    seen = {}
    for k, t in enumerate(reader.TimestepValues):
        reader.UpdatePipeline(t)
        data = servermanager.Fetch(reader)
        it = data.NewIterator()
        it.InitTraversal()
        blocks = []
        while not it.IsDoneWithTraversal():
            blocks.append(it.GetCurrentDataObject())
            it.GoToNextItem()
        # ParaView drops the grid names of a spatial collection: the blocks come in the
        # order the XDMF lists them, which is GRIDS without the empty ones; the arrays tell them apart.
        for b in blocks:
            points = [b.GetPointData().GetArrayName(i) for i in range(b.GetPointData().GetNumberOfArrays())]
            cells = [b.GetCellData().GetArrayName(i) for i in range(b.GetCellData().GetNumberOfArrays())]
            if "radius" in points:
                name = "balls"
            elif "mode" in points:
                name = "broken"
            elif "wall" in cells:
                name = "walls"
            elif "moment_n" in cells:
                name = "bonds"
            else:
                name = "contacts"
            seen[(name, k)] = b.GetNumberOfCells()
            print(k, name, b.GetNumberOfPoints(), b.GetNumberOfCells(), ",".join(points), ",".join(cells))
            if b.GetNumberOfPoints() == 0:
                problems.append(f"step {k}: grid {name} has no points")
    for w in wanted:
        grid, rest = w.split("=")
        count, step = rest.split("@")
        got = seen.get((grid, int(step)), 0)
        if got != int(count):
            problems.append(f"time step {step}: grid {grid} has {got} cells, expected {count}")
    for p in problems:
        print(p)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2:]))
