"""Reading graindamp's ParaView output (README 'ParaView'): the .pvd collections of a run's
frames and the VTK XML files they list (the plate's .vtr or .vtu, the particles' and the
container's .vtp), with VTK's Python readers. Used by tests/test_vtk_output.py and
validation/render_vtk_frame.py."""

import os
import xml.etree.ElementTree as ElementTree

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy


def collection(path):
    """The (time, file) pairs a .pvd collection lists, [] where there is no file."""
    if not os.path.exists(path):
        return []
    return [(float(d.get("timestep")), d.get("file"))
            for d in ElementTree.parse(path).getroot().iter("DataSet")]


def read(path):
    """A .vtr, .vtu or .vtp file's data set."""
    reader = {".vtr": vtk.vtkXMLRectilinearGridReader, ".vtu": vtk.vtkXMLUnstructuredGridReader,
              ".vtp": vtk.vtkXMLPolyDataReader}[os.path.splitext(path)[1]]()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def points_of(data):
    """The points of a data set as an (n, 3) array (a rectilinear grid's from its axes)."""
    if isinstance(data, vtk.vtkRectilinearGrid):
        x, y, z = (vtk_to_numpy(a) for a in (data.GetXCoordinates(), data.GetYCoordinates(),
                                             data.GetZCoordinates()))
        return np.array([(xi, yj, zk) for zk in z for yj in y for xi in x])
    return vtk_to_numpy(data.GetPoints().GetData())


def array(data, name):
    """A point-data array by name as a numpy array, None if the data set has none."""
    a = data.GetPointData().GetArray(name)
    return None if a is None else vtk_to_numpy(a)


def lines_of(data):
    """The point pairs of a poly data set's two-point lines, as an (n, 2) array."""
    return vtk_to_numpy(data.GetLines().GetData()).reshape(-1, 3)[:, 1:]
