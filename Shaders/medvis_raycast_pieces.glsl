// medvis_raycast_pieces.glsl: one piece of a distributed volume (ParaView's ranks) on the global
// sample lattice (MEDVIS_GHOST_FACES, only with MEDVIS_GLOBAL_LATTICE). A piece delivered with
// ghost layers has a data box (in_boxMin/Max, its own cells) smaller than its texture; a face of
// that box where ghosts lie beyond it is a cut between two pieces, not the volume's surface.
// There the segment does not take an exact sample on the face (the standalone rule for a real
// face): its end moves to the first lattice point at or beyond the face. The neighbour's segment
// starts on that same point, so each piece takes it as an end sample with half the trapezoidal
// weight, and the two halves composited by "over" give the one full-weight sample of the whole
// volume's ray: the pieces' quadrature is the whole's. The point lies less than one step beyond
// the face, inside the ghost layer while the step is at most one voxel. Joined into
// medvis_raycast_fs.glsl at its tag MEDVIS::Pieces.

#ifdef MEDVIS_GHOST_FACES
uniform vec3 in_ghostLo; // 1 where the box's lower face along the axis is a cut (ghosts beyond)
uniform vec3 in_ghostHi; // the same for the upper faces

// The first lattice point (whole steps of ds from the near plane, shifted by `shift` steps) at
// or beyond ray parameter s.
float latticeAtOrAfter(float s, float ds, float shift)
{
  return (ceil(s / ds - shift) + shift) * ds;
}

// Moves the segment's ends that lie on cut faces of the box onto the lattice (see above).
void snapToCutFaces(inout float sStart, inout float sEnd, float ds, float shift)
{
  vec3 tNear;
  vec3 tFar;
  boxSlabs(g_origin, g_dir, tNear, tFar);
  vec2 box = intersectBox(g_origin, g_dir);
  // The entry face: the axis whose slab the ray enters last; a lower face when it moves up.
  bool entersCut = false;
  bool exitsCut = false;
  for (int a = 0; a < 3; ++a)
  {
    if (tNear[a] == box.x)
    {
      entersCut = entersCut || (g_dir[a] > 0.0 ? in_ghostLo[a] : in_ghostHi[a]) > 0.5;
    }
    if (tFar[a] == box.y)
    {
      exitsCut = exitsCut || (g_dir[a] > 0.0 ? in_ghostHi[a] : in_ghostLo[a]) > 0.5;
    }
  }
  // Only a segment that starts (ends) on the box itself: not on the near plane, a clip plane or
  // the opaque scene.
  if (entersCut && sStart == box.x)
  {
    sStart = latticeAtOrAfter(sStart, ds, shift);
  }
  if (exitsCut && sEnd == box.y)
  {
    sEnd = latticeAtOrAfter(sEnd, ds, shift);
  }
}
#endif
