#!/usr/bin/env python3
"""VTK's own reader (Debian's python3-vtk9) on the files Sulci writes.

  vtk_read_check.py BINARY.vtu ASCII.vtu [SERIES.pvd]

Both files must read without error into the same grid of tetrahedra with
the same arrays (to the ASCII file's nine digits), and every file the
collection lists must read. Exit 77 where VTK is not installed (ctest's
SKIP_RETURN_CODE), 1 on a failed check.
"""
import os
import sys
import xml.etree.ElementTree as ET

try:
    import vtk
except ImportError:
    print("vtk_read_check: SKIPPED: VTK's python module is not installed (apt-get install python3-vtk9)")
    sys.exit(77)


def load(path):
    reader = vtk.vtkXMLUnstructuredGridReader()
    reader.SetFileName(path)
    # VTK reports problems through its output window, not exceptions.
    errors = vtk.vtkStringOutputWindow()
    vtk.vtkOutputWindow.SetInstance(errors)
    reader.Update()
    text = errors.GetOutput()
    if reader.GetErrorCode() or "ERR" in text or "Error" in text:
        raise SystemExit("vtk_read_check: FAILED: VTK could not read %s: %s" % (path, text.strip()))
    return reader.GetOutput()


def values(array):
    n = array.GetNumberOfTuples() * array.GetNumberOfComponents()
    return [array.GetValue(i) for i in range(n)]


def same(name, a, b):
    if a is None or b is None:
        raise SystemExit("vtk_read_check: FAILED: array %s is missing" % name)
    x, y = values(a), values(b)
    if len(x) != len(y) or a.GetNumberOfComponents() != b.GetNumberOfComponents():
        raise SystemExit("vtk_read_check: FAILED: %s differs in shape" % name)
    worst = max((abs(p - q) / max(1.0, abs(p)) for p, q in zip(x, y)), default=0.0)
    if worst > 1e-8:
        raise SystemExit("vtk_read_check: FAILED: %s differs by %g" % (name, worst))
    return len(x)


def main(argv):
    if len(argv) not in (3, 4):
        print(__doc__, file=sys.stderr)
        return 2
    binary, ascii_grid = load(argv[1]), load(argv[2])
    points, cells = binary.GetNumberOfPoints(), binary.GetNumberOfCells()
    if (points, cells) != (ascii_grid.GetNumberOfPoints(), ascii_grid.GetNumberOfCells()) or cells == 0:
        raise SystemExit("vtk_read_check: FAILED: the grids differ or are empty")
    if any(binary.GetCellType(i) != vtk.VTK_TETRA for i in range(cells)):
        raise SystemExit("vtk_read_check: FAILED: a cell is not a tetrahedron")
    n = same("positions", binary.GetPoints().GetData(), ascii_grid.GetPoints().GetData())
    for name in ("displacement", "contact"):
        n += same(name, binary.GetPointData().GetArray(name), ascii_grid.GetPointData().GetArray(name))
    for name in ("J", "energy_density", "stress"):
        n += same(name, binary.GetCellData().GetArray(name), ascii_grid.GetCellData().GetArray(name))
    for i in range(0, cells, max(1, cells // 50)):
        a, b = binary.GetCell(i), ascii_grid.GetCell(i)
        if [a.GetPointId(k) for k in range(4)] != [b.GetPointId(k) for k in range(4)]:
            raise SystemExit("vtk_read_check: FAILED: cell %d has other points" % i)
    print("vtk_read_check: VTK %s reads %s and %s: %d points, %d tetrahedra, %d values equal"
          % (vtk.vtkVersion.GetVTKVersion(), argv[1], argv[2], points, cells, n))
    if len(argv) == 4:
        root = ET.parse(argv[3]).getroot()
        files = [ds.get("file") for ds in root.iter("DataSet")]
        for f in files:
            if load(os.path.join(os.path.dirname(argv[3]), f)).GetNumberOfCells() != cells:
                raise SystemExit("vtk_read_check: FAILED: %s holds another grid" % f)
        print("vtk_read_check: and the %d files %s lists" % (len(files), argv[3]))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
