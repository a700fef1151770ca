#!/usr/bin/python3
"""Opens a run's frames with VTK's own readers, the classes ParaView uses (Debian's python3-vtk9).

usage: /usr/bin/python3 tools/vtk_read_frames.py RUN_FOLDER | COLLECTION.pvd

Reads RUN_FOLDER/frames/frames.pvd, or the collection named (the run's frames.pvd is the same with
its files named from the run's folder), as XML (VTK has no PVD reader of its own, ParaView's
vtkPVDReader reads these same DataSet entries) and each NNNN.vtp it lists, from the collection's
folder, with vtkXMLPolyDataReader. Prints one line per frame, tab-separated:

    timestep  file  points  discs  contacts  polylines  point_arrays  cell_arrays

discs / contacts / polylines: cells whose `kind` is 0 / 2 / 1; arrays comma-joined, sorted. Exits
1 when the collection or a frame cannot be read (VTK's error messages on stderr).
"""
import os
import sys
import xml.etree.ElementTree as ET

from vtkmodules.vtkCommonCore import vtkCommand
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader


def arrays(data):
    return ",".join(sorted(data.GetArrayName(i) for i in range(data.GetNumberOfArrays()))) or "-"


def main(path):
    collection = path if path.endswith(".pvd") else os.path.join(path, "frames", "frames.pvd")
    folder = os.path.dirname(collection)
    root = ET.parse(collection).getroot()
    if root.get("type") != "Collection":
        sys.exit(f"{collection}: not a VTK Collection file")
    errors = []
    for entry in root.iter("DataSet"):
        reader = vtkXMLPolyDataReader()
        reader.AddObserver(vtkCommand.ErrorEvent, lambda obj, event: errors.append(entry.get("file")))
        reader.SetFileName(os.path.join(folder, entry.get("file")))
        reader.Update()
        poly = reader.GetOutput()
        kind = poly.GetCellData().GetArray("kind")
        counts = [0, 0, 0]
        for c in range(poly.GetNumberOfCells()):
            k = int(kind.GetTuple1(c)) if kind else -1
            if 0 <= k <= 2:
                counts[k] += 1
        print("\t".join(str(v) for v in (entry.get("timestep"), entry.get("file"), poly.GetNumberOfPoints(),
                                         counts[0], counts[2], counts[1], arrays(poly.GetPointData()),
                                         arrays(poly.GetCellData()))))
    if errors:
        sys.exit(f"VTK could not read: {', '.join(errors)}")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
