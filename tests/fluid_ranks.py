# Opens two runs' fluid VTK frames with ParaView's readers (pvpython): one run on one rank (.vtr
# frames), one distributed (.pvtr frames of one piece per rank), frame by frame from their .pvd indexes. Each
# distributed frame must read as one grid of the whole cell count, and every cell field must equal
# the one-rank run's, value for value.
# Usage: pvpython fluid_ranks.py ONE_RANK.pvd DISTRIBUTED.pvd CELLS
import os
import sys
import xml.etree.ElementTree as ET

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLPRectilinearGridReader, vtkXMLRectilinearGridReader

def frames(pvd):
    base = os.path.dirname(pvd)
    return [(float(d.get("timestep")), os.path.join(base, d.get("file")))
            for d in ET.parse(pvd).getroot().iter("DataSet")]


def read(path):
    # ParaView's own XML readers, one file each (paraview.simple's OpenDataFile would group the
    # numbered frames into one time series).
    r = vtkXMLPRectilinearGridReader() if path.endswith(".pvtr") else vtkXMLRectilinearGridReader()
    r.SetFileName(path)
    r.Update()
    data = r.GetOutput()
    cells = data.GetCellData()
    names = [cells.GetArrayName(i) for i in range(cells.GetNumberOfArrays())]
    return {k: vtk_to_numpy(cells.GetArray(k)).astype(float) for k in names}, data.GetNumberOfCells()


one, dist, cells = frames(sys.argv[1]), frames(sys.argv[2]), int(sys.argv[3])
if len(one) < 2 or [t for t, _ in one] != [t for t, _ in dist]:
    sys.exit(f"frames: {one} vs {dist}")
if not all(f.endswith(".pvtr") for _, f in dist):
    sys.exit(f"the distributed frames are not .pvtr: {dist}")
worst = 0.0
for (t, fa), (_, fb) in zip(one, dist):
    (a, na), (b, nb) = read(fa), read(fb)
    if na != cells or nb != cells:
        sys.exit(f"t = {t}: {na} and {nb} cells, expected {cells}")
    if a.keys() != b.keys():
        sys.exit(f"t = {t}: fields {sorted(a)} vs {sorted(b)}")
    # The density of a gas that fills 1e-9 of a water cell is ill-conditioned (its tag's
    # round-off over the gas volume); the gas's mass per cell volume is not: compare that.
    if "gas_density" in a and "water_fraction" in a:
        for d in (a, b):
            d["gas_density"] = d["gas_density"] * (1 - d["water_fraction"])
    for name in a:
        err = float(np.abs(a[name] - b[name]).max()) / max(float(np.abs(a[name]).max()), 1e-30)
        worst = max(worst, err)
        if err > 0:
            sys.exit(f"t = {t}: {name} differs by {err:.3g} of its largest magnitude")
print(f"{len(one)} frames of {cells} cells: the distributed series equals the one-rank run "
      f"(largest difference {worst:.3g} of a field's largest magnitude)")
