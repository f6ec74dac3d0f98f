# Manual check, not part of the test run: does ParaView read NAME.xdmf?
#   pvpython --force-offscreen-rendering tests/io/paraview_read_check.py out/NAME.xdmf
# (Debian: apt-get install paraview python3-paraview). For each of ParaView's
# three XDMF readers it loads every time step and checks that the "balls" block
# has one vertex cell per point and the node arrays radius/velocity/spin/force,
# and that a "bonds" block, where present, has 2-node poly-line cells and the
# cell arrays force_n/sigma_max/tau_max. Exits 1 on the first mismatch.
import sys

from paraview import servermanager as sm
from paraview import simple

VTK_POLY_VERTEX, VTK_POLY_LINE = 2, 4


def arrays(data):
    return {data.GetArrayName(i): data.GetArray(i).GetNumberOfComponents()
            for i in range(data.GetNumberOfArrays())}


def blocks(dataset):
    it = dataset.NewIterator()
    it.InitTraversal()
    while not it.IsDoneWithTraversal():
        yield it.GetCurrentDataObject()
        it.GoToNextItem()


def check(reader_name, make):
    reader = make()
    reader.UpdatePipelineInformation()
    times = list(reader.TimestepValues)
    if not times:
        sys.exit(f"{reader_name}: no time steps")
    for t in times:
        reader.UpdatePipeline(t)
        found = {"balls": 0, "bonds": 0}
        for b in blocks(sm.Fetch(reader)):
            cells = {b.GetCellType(i) for i in range(b.GetNumberOfCells())}
            if cells == {VTK_POLY_VERTEX}:
                found["balls"] += 1
                ok = b.GetNumberOfCells() == b.GetNumberOfPoints() and \
                    {"radius": 1, "velocity": 3, "spin": 3, "force": 3}.items() <= arrays(b.GetPointData()).items()
            elif cells == {VTK_POLY_LINE}:
                found["bonds"] += 1
                ok = all(b.GetCell(i).GetNumberOfPoints() == 2 for i in range(b.GetNumberOfCells())) and \
                    {"force_n": 1, "sigma_max": 1, "tau_max": 1}.items() <= arrays(b.GetCellData()).items()
            else:
                ok = False
            if not ok:
                sys.exit(f"{reader_name}: t = {t!r}: unexpected block {b.GetClassName()} cells {cells}")
        if found["balls"] != 1 or found["bonds"] > 1:
            sys.exit(f"{reader_name}: t = {t!r}: blocks {found}")
        print(f"{reader_name}: t = {t!r}: balls, {'bonds' if found['bonds'] else 'no bonds'}")
    simple.Delete(reader)


path = sys.argv[1]
check("Xdmf3ReaderS", lambda: simple.Xdmf3ReaderS(FileName=[path]))
check("Xdmf3ReaderT", lambda: simple.Xdmf3ReaderT(FileName=[path]))
check("XDMFReader", lambda: simple.XDMFReader(FileNames=[path]))
print("ParaView reads", path)
