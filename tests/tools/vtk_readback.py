#!/usr/bin/python3
"""Reads a run's vtk/ folder back through VTK's own readers and prints it as JSON, for the scenes tests.

    /usr/bin/python3 tests/tools/vtk_readback.py RUN_DIR/vtk/run.pvd

The .pvd is parsed as the XML it is (its DataSet entries: timestep, part, file); every .vtp it lists is read
with vtkXMLPolyDataReader. Output: {"entries": [...], "files": {name: {"points": [[x, y, z], ...],
"lines": [[a, b], ...], "point_data": {...}, "cell_data": {...}, "field_data": {...}, "comment": "..."}}}.
Doubles are printed with Python's repr, which round-trips. Exits 1 when VTK cannot be imported or a file
does not read: the test then fails, it never skips.
"""
import json
import os
import sys
import xml.etree.ElementTree as ET

from vtkmodules.vtkCommonCore import vtkIdList
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader


def values(a):
    """A VTK array as a list: numbers for one component, lists of them for more (no numpy needed)."""
    n = a.GetNumberOfComponents()
    if n == 1:
        return [a.GetTuple1(k) for k in range(a.GetNumberOfTuples())]
    return [list(a.GetTuple(k)) for k in range(a.GetNumberOfTuples())]


def arrays(data):
    return {data.GetArray(k).GetName(): values(data.GetArray(k)) for k in range(data.GetNumberOfArrays())}


def read_vtp(path):
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    if reader.GetErrorCode() != 0:
        raise RuntimeError("vtkXMLPolyDataReader failed on " + path)
    poly = reader.GetOutput()
    points = values(poly.GetPoints().GetData()) if poly.GetNumberOfPoints() else []
    ids = vtkIdList()
    lines = []
    for c in range(poly.GetNumberOfLines()):
        poly.GetLines().GetCellAtId(c, ids)
        lines.append([int(ids.GetId(m)) for m in range(ids.GetNumberOfIds())])
    with open(path, encoding="utf-8") as f:
        f.readline()
        comment = f.readline().strip()
    return {"points": points, "lines": lines, "point_data": arrays(poly.GetPointData()),
            "cell_data": arrays(poly.GetCellData()), "field_data": arrays(poly.GetFieldData()), "comment": comment}


def main():
    pvd = sys.argv[1]
    folder = os.path.dirname(pvd)
    with open(pvd, encoding="utf-8") as f:
        f.readline()
        comment = f.readline().strip()
    root = ET.parse(pvd).getroot()
    entries = [{"time": float(d.get("timestep")), "part": int(d.get("part")), "file": d.get("file")}
               for d in root.iter("DataSet")]
    files = {}
    for e in entries:
        if e["file"] not in files:
            files[e["file"]] = read_vtp(os.path.join(folder, e["file"]))
    json.dump({"comment": comment, "entries": entries, "files": files}, sys.stdout)


if __name__ == "__main__":
    main()
