#!/usr/bin/env python3
"""An independent reader of the VTK XML files Sulci writes (standard library only).

It parses .vtu files the way VTK documents them, not the way Sulci writes
them: ASCII arrays, or raw appended data with or without the zlib
compressor and with UInt32 or UInt64 headers. Used by ctest:

  vtu_read.py compare BINARY.vtu ASCII.vtu [TOLERANCE]
                                             the two files hold one grid (to a
                                             relative TOLERANCE, default 1e-8)
  vtu_read.py check FILE.vtu                 a well-formed tetrahedral grid
  vtu_read.py series RUN/FILE.pvd [COUNT]    a collection whose files all read

Exit status 0 when every check passes; otherwise 1 with the reason.
"""
import math
import os
import struct
import sys
import xml.etree.ElementTree as ET
import zlib

TYPES = {
    "Int8": "b", "UInt8": "B", "Int16": "h", "UInt16": "H", "Int32": "i", "UInt32": "I",
    "Int64": "q", "UInt64": "Q", "Float32": "f", "Float64": "d",
}


class VtuError(Exception):
    pass


def split_appended(data):
    """The XML part (with the appended section emptied) and the appended bytes."""
    start = data.find(b"<AppendedData")
    if start < 0:
        return data, None
    underscore = data.index(b"_", data.index(b">", start)) + 1
    end = data.rindex(b"</AppendedData>")
    # Appended bytes may hold anything, so the XML is parsed without them.
    xml = data[:underscore - 1] + data[end:]
    return xml, data[underscore:end]


def decode_appended(raw, offset, root, encoding, dtype, count):
    header_type = root.get("header_type", "UInt32")
    hfmt = "<" + TYPES[header_type]
    hsize = struct.calcsize(hfmt)
    compressed = root.get("compressor") is not None
    if compressed and root.get("compressor") != "vtkZLibDataCompressor":
        raise VtuError("unknown compressor " + root.get("compressor"))
    item = struct.calcsize("<" + TYPES[dtype])

    if encoding == "raw":
        pos = offset

        def take(n):
            nonlocal pos
            chunk = raw[pos:pos + n]
            if len(chunk) != n:
                raise VtuError("appended data ends inside an array (offset %d)" % offset)
            pos += n
            return chunk
    elif encoding == "base64":
        # VTK encodes a compressed array's header and blocks as separate
        # base64 runs; Sulci writes raw only, so this reader stops here.
        raise VtuError("base64 appended data is not read by this test reader")
    else:
        raise VtuError("unknown encoding " + encoding)

    if not compressed:
        nbytes = struct.unpack(hfmt, take(hsize))[0]
        body = take(nbytes)
    else:
        nblocks, block_size, last_size = struct.unpack("<" + TYPES[header_type] * 3, take(3 * hsize))
        sizes = struct.unpack("<" + TYPES[header_type] * nblocks, take(nblocks * hsize))
        parts = []
        for b, csize in enumerate(sizes):
            part = zlib.decompress(take(csize))
            want = last_size if b == nblocks - 1 else block_size
            if len(part) != want:
                raise VtuError("block %d inflates to %d bytes, its header says %d" % (b, len(part), want))
            parts.append(part)
        body = b"".join(parts)
    if len(body) != count * item:
        raise VtuError("array holds %d bytes, %d values of %s need %d" % (len(body), count, dtype, count * item))
    return list(struct.unpack("<%d%s" % (count, TYPES[dtype]), body))


def read_vtu(path):
    with open(path, "rb") as f:
        data = f.read()
    xml, raw = split_appended(data)
    root = ET.fromstring(xml)
    if root.tag != "VTKFile" or root.get("type") != "UnstructuredGrid":
        raise VtuError(path + " is not a VTK UnstructuredGrid file")
    if root.get("byte_order", "LittleEndian") != "LittleEndian":
        raise VtuError("only little-endian files are read")
    appended = root.find("AppendedData")
    encoding = appended.get("encoding", "base64") if appended is not None else None
    piece = root.find("UnstructuredGrid/Piece")
    npoints, ncells = int(piece.get("NumberOfPoints")), int(piece.get("NumberOfCells"))
    grid = {"points": npoints, "cells": ncells, "arrays": {}, "format": set()}
    sizes = {"Points": npoints, "PointData": npoints, "CellData": ncells, "Cells": None}
    for section, rows in sizes.items():
        node = piece.find(section)
        if node is None:
            continue
        for array in node.findall("DataArray"):
            name, dtype = array.get("Name"), array.get("type")
            comps = int(array.get("NumberOfComponents", "1"))
            fmt = array.get("format")
            grid["format"].add(fmt)
            if fmt == "ascii":
                text = (array.text or "").split()
                values = [float(v) if dtype.startswith("Float") else int(v) for v in text]
            elif fmt == "appended":
                if raw is None:
                    raise VtuError(name + " is appended but the file has no AppendedData")
                count = None
                if rows is not None:
                    count = rows * comps
                elif name == "connectivity":
                    count = None  # known from offsets; read after them
                elif name in ("offsets", "types"):
                    count = ncells
                if count is None:
                    grid["arrays"][name] = ("pending", array, dtype, comps)
                    continue
                values = decode_appended(raw, int(array.get("offset")), root, encoding, dtype, count)
            else:
                raise VtuError("format " + str(fmt) + " of " + name + " is not read")
            grid["arrays"][name] = (values, comps)
    pending = grid["arrays"].get("connectivity")
    if pending and pending[0] == "pending":
        offsets = grid["arrays"]["offsets"][0]
        count = offsets[-1] if offsets else 0
        grid["arrays"]["connectivity"] = (
            decode_appended(raw, int(pending[1].get("offset")), root, encoding, pending[2], count),
            pending[3])
    return grid


def check_grid(path, grid):
    arrays = grid["arrays"]
    for name in ("positions", "connectivity", "offsets", "types"):
        if name not in arrays:
            raise VtuError("%s has no %s array" % (path, name))
    positions = arrays["positions"][0]
    if len(positions) != 3 * grid["points"]:
        raise VtuError("%s: %d position values for %d points" % (path, len(positions), grid["points"]))
    if not all(math.isfinite(v) for v in positions):
        raise VtuError(path + ": a position is not finite")
    for name in ("connectivity", "offsets", "types"):
        # VTK's reader refuses cell arrays of more than one component.
        if arrays[name][1] != 1:
            raise VtuError("%s: %s has %d components; VTK reads only 1" % (path, name, arrays[name][1]))
    offsets, types, conn = arrays["offsets"][0], arrays["types"][0], arrays["connectivity"][0]
    if len(offsets) != grid["cells"] or len(types) != grid["cells"]:
        raise VtuError(path + ": offsets or types do not hold one value per cell")
    if any(t != 10 for t in types):
        raise VtuError(path + ": a cell is not a tetrahedron (VTK type 10)")
    if offsets != [4 * (k + 1) for k in range(grid["cells"])]:
        raise VtuError(path + ": the offsets are not 4, 8, 12, ...")
    if len(conn) != 4 * grid["cells"]:
        raise VtuError(path + ": connectivity does not hold four points per cell")
    bad = [p for p in conn if p < 0 or p >= grid["points"]]
    if bad:
        raise VtuError("%s: connectivity index %d is outside 0..%d" % (path, bad[0], grid["points"] - 1))
    for name in ("J", "energy_density", "stress"):
        if name in arrays and len(arrays[name][0]) != grid["cells"] * arrays[name][1]:
            raise VtuError("%s: %s does not hold one value per cell" % (path, name))
    for name in ("displacement", "contact"):
        if name in arrays and len(arrays[name][0]) != grid["points"] * arrays[name][1]:
            raise VtuError("%s: %s does not hold one value per point" % (path, name))


def compare(binary_path, ascii_path, tolerance=1e-8):
    b, a = read_vtu(binary_path), read_vtu(ascii_path)
    check_grid(binary_path, b)
    check_grid(ascii_path, a)
    if b["format"] != {"appended"}:
        raise VtuError("%s is not all appended data: %s" % (binary_path, sorted(b["format"])))
    if a["format"] != {"ascii"}:
        raise VtuError("%s is not all ASCII" % ascii_path)
    if (b["points"], b["cells"]) != (a["points"], a["cells"]):
        raise VtuError("point and cell counts differ: %s vs %s" % ((b["points"], b["cells"]), (a["points"], a["cells"])))
    if sorted(b["arrays"]) != sorted(a["arrays"]):
        raise VtuError("the arrays differ: %s vs %s" % (sorted(b["arrays"]), sorted(a["arrays"])))
    compared = 0
    for name, (values, comps) in b["arrays"].items():
        other, other_comps = a["arrays"][name]
        if comps != other_comps or len(values) != len(other):
            raise VtuError(name + ": shapes differ")
        for k, (x, y) in enumerate(zip(values, other)):
            # ASCII holds 9 significant digits (Float32 about 7).
            if abs(x - y) > tolerance * max(1.0, abs(x), abs(y)):
                raise VtuError("%s[%d]: binary %r, ASCII %r" % (name, k, x, y))
        compared += len(values)
    print("vtu_read: %s and %s hold the same %d points and %d cells (%d values compared)"
          % (binary_path, ascii_path, b["points"], b["cells"], compared))


def series(pvd_path, want_count=None):
    root = ET.parse(pvd_path).getroot()
    if root.tag != "VTKFile" or root.get("type") != "Collection":
        raise VtuError(pvd_path + " is not a VTK Collection")
    sets = root.findall("Collection/DataSet")
    if want_count is not None and len(sets) != want_count:
        raise VtuError("%s lists %d data sets, expected %d" % (pvd_path, len(sets), want_count))
    times, cells = [], None
    folder = os.path.dirname(pvd_path)
    for ds in sets:
        times.append(float(ds.get("timestep")))
        path = os.path.join(folder, ds.get("file"))
        grid = read_vtu(path)
        check_grid(path, grid)
        if cells is not None and grid["cells"] != cells:
            raise VtuError(path + ": cell count changes within the series")
        cells = grid["cells"]
    if times != sorted(times) or len(set(times)) != len(times):
        raise VtuError(pvd_path + ": time steps are not strictly increasing: %s" % times)
    print("vtu_read: %s lists %d readable grids, times %s" % (pvd_path, len(sets), times))


def main(argv):
    try:
        if len(argv) in (4, 5) and argv[1] == "compare":
            compare(argv[2], argv[3], float(argv[4]) if len(argv) == 5 else 1e-8)
        elif len(argv) == 3 and argv[1] == "check":
            grid = read_vtu(argv[2])
            check_grid(argv[2], grid)
            print("vtu_read: %s: %d points, %d cells" % (argv[2], grid["points"], grid["cells"]))
        elif len(argv) in (3, 4) and argv[1] == "series":
            series(argv[2], int(argv[3]) if len(argv) == 4 else None)
        else:
            print(__doc__, file=sys.stderr)
            return 2
    except (VtuError, OSError, ET.ParseError, zlib.error, struct.error, KeyError, ValueError) as e:
        print("vtu_read: FAILED: %s" % e, file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
