// medvis_raycast_cropping.glsl: cropping (vtkVolumeMapper::SetCropping). The six region planes
// in texture space and the 27 region flags, and the cut of a ray's visible segments by the
// visible regions (cropSegments). The definition and its CPU twin: medvis::CropSegments,
// Private/vtkMedVisCropping.h (regions x + 3y + 9z, VTK's numbering; a piece of the ray between
// two plane crossings takes the region of its midpoint; adjacent visible pieces merge, so an
// all-on crop samples exactly as no crop).
// Joined into medvis_raycast_fs.glsl at its tag MEDVIS::Cropping.

#ifdef MEDVIS_CROP
uniform vec3 in_cropLo;  // per axis the lower region plane, texture space (in_cropLo <= in_cropHi)
uniform vec3 in_cropHi;  // ... and the upper one
uniform int in_cropFlags; // bit x + 3y + 9z: region (x, y, z) visible

// The region index of texture position p, with the region planes moved down by `snap` (the ray's
// rounding along the axes it is parallel to, 0 along the others).
int cropRegionAt(vec3 p, vec3 snap)
{
  // VTK's < / >= test per axis.
  ivec3 cell = ivec3(step(in_cropLo - snap, p) + step(in_cropHi - snap, p));
  return cell.x + 3 * cell.y + 9 * cell.z;
}

// Cuts the `count` segments of `segments` by the visible regions, in place; returns the new count
// (at most MEDVIS_CROP_MAX_SEGMENTS per input segment).
int cropSegments(vec3 origin, vec3 dir, inout vec2 segments[MEDVIS_MAX_SEGMENTS], int count)
{
  // Crossings with the six planes along the whole line (a ray parallel to a plane gets a huge
  // parameter of the right sign, as in intersectBox: it never crosses inside a segment).
  vec3 sgn = mix(vec3(1.0), vec3(-1.0), lessThan(dir, vec3(0.0)));
  vec3 invDir = sgn / max(abs(dir), vec3(1e-30));
  vec3 tLo = (in_cropLo - origin) * invDir;
  vec3 tHi = (in_cropHi - origin) * invDir;
  // Along an axis where the ray moves less than its rounding (rayRounding) it is parallel to
  // that axis's planes: no crossing, and a ray lying in a plane (rounded to either side of it)
  // takes the cell above it, as VTK's >= test gives in double.
  vec3 eps = rayRounding(origin, dir);
  bvec3 parallel = lessThanEqual(abs(dir), eps);
  tLo = mix(tLo, vec3(-3.4e38), parallel);
  tHi = mix(tHi, vec3(-3.4e38), parallel);
  vec3 snap = mix(vec3(0.0), eps, parallel);
  vec2 inputs[2];
  int inputCount = min(count, 2);
  for (int k = 0; k < inputCount; ++k)
  {
    inputs[k] = segments[k];
  }
  int n = 0;
  for (int k = 0; k < inputCount; ++k)
  {
    float s0 = inputs[k].x;
    float s1 = inputs[k].y;
    float cuts[8];
    cuts[0] = s0;
    cuts[1] = clamp(tLo.x, s0, s1);
    cuts[2] = clamp(tHi.x, s0, s1);
    cuts[3] = clamp(tLo.y, s0, s1);
    cuts[4] = clamp(tHi.y, s0, s1);
    cuts[5] = clamp(tLo.z, s0, s1);
    cuts[6] = clamp(tHi.z, s0, s1);
    cuts[7] = s1;
    // Insertion sort of the six crossings.
    for (int i = 2; i <= 6; ++i)
    {
      float v = cuts[i];
      int j = i - 1;
      while (j >= 1 && cuts[j] > v)
      {
        cuts[j + 1] = cuts[j];
        --j;
      }
      cuts[j + 1] = v;
    }
    bool previousVisible = false;
    for (int i = 0; i < 7; ++i)
    {
      float a = cuts[i];
      float b = cuts[i + 1];
      if (!(b > a))
      {
        continue; // an empty piece neither adds nor separates
      }
      int region = cropRegionAt(origin + (0.5 * (a + b)) * dir, snap);
      bool visible = ((in_cropFlags >> region) & 1) != 0;
      if (visible && previousVisible)
      {
        segments[n - 1].y = b; // adjacent visible cells: one segment
      }
      else if (visible)
      {
        segments[n++] = vec2(a, b);
      }
      previousVisible = visible;
    }
  }
  return n;
}
#endif
