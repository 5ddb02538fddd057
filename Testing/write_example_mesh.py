"""Writes an STL for the mesh example's --mesh test: a sphere (r 25 mm) and a rod (r 5 mm)
through it, placed in the head phantom's millimetre frame.

    write_example_mesh.py OUT.stl
"""
import sys

from vtkmodules.vtkFiltersCore import vtkAppendPolyData, vtkTriangleFilter
from vtkmodules.vtkFiltersSources import vtkCylinderSource, vtkSphereSource
from vtkmodules.vtkIOGeometry import vtkSTLWriter

ball = vtkSphereSource()
ball.SetCenter(-25.0, 10.0, 30.0)
ball.SetRadius(25.0)
ball.SetThetaResolution(48)
ball.SetPhiResolution(24)
rod = vtkCylinderSource()  # along y, front to back through the whole head
rod.SetCenter(30.0, 0.0, -20.0)
rod.SetRadius(5.0)
rod.SetHeight(260.0)
rod.SetResolution(32)
both = vtkAppendPolyData()
both.AddInputConnection(ball.GetOutputPort())
both.AddInputConnection(rod.GetOutputPort())
triangles = vtkTriangleFilter()  # STL holds triangles only
triangles.SetInputConnection(both.GetOutputPort())
writer = vtkSTLWriter()
writer.SetInputConnection(triangles.GetOutputPort())
writer.SetFileName(sys.argv[1])
if not writer.Write():
    sys.exit(f"cannot write {sys.argv[1]}")
print("wrote", sys.argv[1])
