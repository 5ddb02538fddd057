"""MedVis VolumeRaycast for Python.

    from medvis import vtkMedVisRaycastMapper, vtkMedVisHeadPhantomSource
    from medvis import vtkMedVisDICOMSeriesReader
    from medvis import vtkMedVisPresetLibrary

The classes are VTK objects: they plug into pipelines built with Debian's `vtk` package.
"""
# The wrapped base classes (vtkVolumeMapper, vtkImageAlgorithm, ...) must be loaded first.
import vtkmodules.vtkCommonExecutionModel  # noqa: F401
import vtkmodules.vtkRenderingCore  # noqa: F401
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401
import vtkmodules.vtkRenderingVolume  # noqa: F401

from .vtkMedVisVolumeRaycast import *  # noqa: F401,F403
from .vtkMedVisDICOMSeries import *  # noqa: F401,F403
from .vtkMedVisPresets import *  # noqa: F401,F403

__all__ = [name for name in dir() if name.startswith("vtkMedVis")]
