"""medvis-web: a browser viewer on vtkMedVisRaycastMapper (trame, server-side rendering).

launcher.py (the command: one session process per page), session.py (the page and its
trame server), scene.py (the VTK scene), remote_area.py (mouse to camera and windowing for
trame-rca), catalog.py (what may be opened under the data folder).
"""
