//VTK::System::Dec
// medvis_raycast_fs.glsl: the ray loop of vtkMedVisRaycastMapper (main(), at the end).
//
// One fragment = one ray. The ray is built in texture space (the 3D texture's [0,1]^3 frame)
// from this pixel's NDC position on the near and far planes, clipped analytically to the data
// box, to the near plane (a camera inside the volume starts on it), and to the opaque scene
// depth; then sampled at a constant world-space step. The mapper compiles one variant per
// feature set (MEDVIS_* defines below), so a scene runs no code for features it does not use.
//
// The other files of Shaders/ are joined in at the //MEDVIS:: tags below
// (Private/vtkMedVisShaderSource.cxx), in this order:
//   medvis_raycast_common.glsl    uniforms, sampling, classification, the ray's state and its
//                                 sample positions
//   medvis_raycast_mask.glsl      masks and label maps: the label at a sample, MEDVIS_CLASSIFY
//   medvis_raycast_clipping.glsl  clip planes: the ray's visible segments, cut faces
//   medvis_raycast_cropping.glsl  cropping: the visible regions cut those segments further
//   medvis_raycast_bricks.glsl    empty-space skipping: bricks and their value ranges
//   medvis_raycast_shading.glsl   gradients, gradient opacity, lighting
//   medvis_raycast_pieces.glsl    a distributed volume's piece: its cut faces on the lattice
//   medvis_raycast_overlays.glsl  several inputs (MEDVIS_OVERLAYS): the ray's interval over all
//                                 of their boxes, their samples combined per sample
//   medvis_raycast_<mode>.glsl    one per blend mode (composite, mip for MIP and MinIP, average,
//                                 additive, isosurface, drr, slice); the variant's MEDVIS_BLEND_<mode>
//                                 define keeps exactly one
//
// The blend mode plugs into the one loop of main() through these functions (all inlined by the
// compiler; nothing is selected at run time):
//   void blendBegin()               once per ray, before the first segment
//   bool blendGoesOn()              false once no further segment can change the pixel
//   int  blendEnterSegment(sStart)  at each segment's start; returns the first sample index
//                                   the loop takes (sample 0 sits on the entry point)
//   bool blendSkipsBrick(tr)        (MEDVIS_BRICKS) true when no sample in a brick whose values
//                                   span tr (window-normalised t) can change the pixel
//   bool blendSample(i, s, sStart, sEnd)  takes sample i of the segment, at s; false when nothing
//                                   further can change the pixel (early termination)
//   void blendEnd()                 writes the colour (and, for isosurfaces, the depth) or
//                                   discards the fragment
// and through two defines:
//   MEDVIS_SAMPLES_EXIT             1: a segment's last sample lies on its exit point; 0: the
//                                   samples lie strictly before it
//   MEDVIS_LEAP_TAKES_LAST          defined: a leap over a skipped brick lands on the brick's last
//                                   sample and takes it (for a mode that compares consecutive
//                                   samples); otherwise it skips every sample inside the brick
//   MEDVIS_SEGMENT_ENDS             defined: blendSegmentEnds(sStart, sEnd) is called once per
//                                   segment before its samples (MIP, MinIP with overlays: each
//                                   input on its own box entry and exit), whatever the proxy keeps
// and, for modes that use the proxy of visible bricks (MEDVIS_PROXY, vtkMedVisBrickProxy: each
// ray spans only the visible bricks it crosses), through
//   MEDVIS_PROXY_EMPTY_DISCARDS     defined: a ray that crosses no visible brick draws nothing
//   MEDVIS_PROXY_OUTSIDE()          what the samples outside the visible span add to the pixel
//                                   (MIP, MinIP: a value beyond the window, all classify alike)
//
// Empty-space skipping (MEDVIS_BRICKS) leaps over bricks inside the loop where MEDVIS_LEAP is
// defined; the proxy restricts each ray before the loop.
//MEDVIS::Defines

//VTK::Output::Dec

in vec2 texCoord; // [0,1] across the viewport (the quad spans it)

//MEDVIS::Common
//MEDVIS::Mask
//MEDVIS::Clipping
//MEDVIS::Cropping
//MEDVIS::Bricks
//MEDVIS::Shading
//MEDVIS::Pieces
//MEDVIS::Overlays
//MEDVIS::Blend

#ifndef MEDVIS_SAMPLES_EXIT
#error no blend mode: the variant defines no MEDVIS_BLEND_ mode that a blend file handles
#endif

void main()
{
  workBegin();
#ifdef MEDVIS_PROXY
  // The visible bricks' crossings on this ray (vtkMedVisBrickProxy), first: a ray that meets no
  // visible brick shows nothing and costs this one fetch, unless the near plane cuts the box (it
  // may start inside them without crossing a face; it then marches in full).
  vec4 crossings = texelFetch(in_proxy, ivec2(gl_FragCoord.xy - in_viewport.xy), 0);
  bool crossesVisible = crossings.x < MEDVIS_PROXY_NONE || crossings.y < MEDVIS_PROXY_NONE;
#ifdef MEDVIS_PROXY_EMPTY_DISCARDS
  if (!crossesVisible && in_proxyFallback == 0)
  {
    workFlush();
    discard;
  }
#endif
#endif
  vec2 ndcXY = texCoord * 2.0 - 1.0;
  // Ray parameter s: 0 on the near plane, 1 on the far plane.
  g_origin = unproject(ndcXY, -1.0);
  g_dir = unproject(ndcXY, 1.0) - g_origin;

  vec2 box = intersectBox(g_origin, g_dir);
#ifdef MEDVIS_OVERLAYS
  box = overlaysRayInterval(box); // the union of every input's box interval
#endif
  g_rayStart = max(box.x, 0.0);
  float rayEnd = min(box.y, 1.0);
#ifdef MEDVIS_SCENE_DEPTH
  float depth = texelFetch(in_sceneDepth, ivec2(gl_FragCoord.xy - in_viewport.xy), 0).r;
  if (depth < 1.0)
  {
    vec3 hit = unproject(ndcXY, depth * 2.0 - 1.0);
    rayEnd = min(rayEnd, dot(hit - g_origin, g_dir) / dot(g_dir, g_dir));
  }
#endif
  if (!(rayEnd > g_rayStart))
  {
    workFlush();
    discard;
  }
#ifdef MEDVIS_PROXY
  // The span of the visible bricks on this ray, one voxel wider on each side (the whole ray
  // where it crosses none: the fallback above).
  float visibleFrom = g_rayStart;
  float visibleTo = rayEnd;
  if (!crossesVisible && in_proxyFallback == 0)
  {
    visibleFrom = 3.4e38; // no sample of this ray can change the pixel
    visibleTo = -3.4e38;
  }
  else if (crossesVisible)
  {
    float voxel = 1.0 / length(g_dir * in_volumeDims);
    // First crossing an exit: the ray starts inside; last crossing an entry: it ends inside.
    // Where the near plane cuts the box a ray may also start inside and miss its first exit (a
    // gap between two faces that reach behind the eye, clipped by the rasteriser: the likely
    // cause of one pixel of 96x96 off by 199/255 in TestMedVisRaycastOverlays' inner-inside):
    // its first crossing on record is then a later entry, so every ray of such a frame starts
    // where it starts.
    visibleFrom = crossings.y < crossings.x || in_proxyFallback != 0 ? g_rayStart : crossings.x - voxel;
    visibleTo = -crossings.w > -crossings.z ? rayEnd : -crossings.z + voxel;
  }
#endif
  vec2 segments[MEDVIS_MAX_SEGMENTS];
  int segmentCount = visibleSegments(g_origin, g_dir, g_rayStart, rayEnd, segments);
#ifdef MEDVIS_CROP
  segmentCount = cropSegments(g_origin, g_dir, segments, segmentCount);
#endif
  if (segmentCount == 0)
  {
    workFlush();
    discard;
  }

  // Constant world-space step, whatever the spacing, direction matrix or volume scale.
  g_worldPerS = length(in_textureToWorldLinear * g_dir);
  g_ds = in_stepWorld / g_worldPerS;
#ifdef MEDVIS_SHADE
  // From the sample towards the eye, per ray (the ray's direction in world space).
  g_toEye = -normalize(in_textureToWorldLinear * g_dir);
#endif
#ifdef MEDVIS_JITTER
  // Interleaved gradient noise (Jimenez 2014): neighbouring pixels start their rays at
  // well-spread fractions of a step, so coarse steps give fine noise instead of wood-grain
  // banding. The pattern is fixed per pixel, so re-rendering a still scene does not flicker.
  g_jitter = 1.0 - fract(52.9829189 * fract(dot(gl_FragCoord.xy, vec2(0.06711056, 0.00583715))));
#else
  g_jitter = 1.0;
#endif
#ifdef MEDVIS_GLOBAL_LATTICE
  // Samples at whole steps from the eye (s = in_latticeEyeS on every ray: the same world points
  // for every piece of a volume and whatever the near plane), shifted by the pixel's jitter:
  // each segment's g_jitter is set below.
  float latticeShift = fract(1.0 - g_jitter + in_latticeEyeS / g_ds); // in steps
#endif
#ifdef MEDVIS_LEAP
  brickRayBegin(g_origin, g_dir);
#endif
#if MEDVIS_SAMPLES_EXIT
  int lastIndex = in_maxSteps;
#else
  int lastIndex = in_maxSteps - 1;
#endif

  // Each visible segment is marched from its own start, its first sample exactly on the entry
  // (a cut face shows the data on the plane), its last on the exit point (MEDVIS_SAMPLES_EXIT)
  // or the last grid position before it.
  blendBegin();
  for (int k = 0; k < segmentCount && blendGoesOn(); ++k)
  {
    float sStart = segments[k].x;
    float sEnd = segments[k].y;
    float brickEnd = -3.4e38; // samples up to here lie in a brick that matters: no lookup
#ifdef MEDVIS_GHOST_FACES
    snapToCutFaces(sStart, sEnd, g_ds, latticeShift);
#endif
#ifdef MEDVIS_GLOBAL_LATTICE
    // Sample 1 on the first lattice point beyond the entry, in (0, 1] steps (sampleAt).
    g_jitter = 1.0 - fract(sStart / g_ds - latticeShift);
#endif
    int first = blendEnterSegment(sStart);
#ifdef MEDVIS_SEGMENT_ENDS
    blendSegmentEnds(sStart, sEnd); // (the blend file's samples at the segment's own ends)
#endif
#ifdef MEDVIS_PROXY
#ifdef MEDVIS_PROXY_OUTSIDE
    if (sStart < visibleFrom || sEnd > visibleTo)
    {
      MEDVIS_PROXY_OUTSIDE(); // what the samples outside the span add
    }
#endif
    if (sEnd < visibleFrom || sStart > visibleTo)
    {
      continue; // the segment holds no visible brick
    }
    if (visibleFrom > sStart)
    {
      // As a leap: on with the first grid sample beyond the span's start.
      first = max(first, firstIndexAfter(visibleFrom, sStart, g_ds, g_jitter, 0));
    }
#endif
    for (int i = first; i <= lastIndex; ++i)
    {
      float s = sampleAt(i, sStart, sEnd, g_ds, g_jitter);
#ifdef MEDVIS_PROXY
      if (s > visibleTo)
      {
        break; // beyond the last visible brick
      }
#endif
#if !MEDVIS_SAMPLES_EXIT
      // The exit point itself is not a sample of this mode.
      if (s >= sEnd)
      {
        break;
      }
#endif
#ifdef MEDVIS_LEAP
      if (s > brickEnd)
      {
        float sExit;
        vec2 tr = brickRangeT(brickAt(s, sExit));
        MEDVIS_COUNT(MEDVIS_WORK_BRICKS);
#ifdef MEDVIS_OVERLAYS
        overlaysBrickBegin(s, sExit, tr); // which overlays can show anything in this brick
#endif
        if (blendSkipsBrick(tr)
#ifdef MEDVIS_OVERLAYS
          && overlaysSkipBrick() // and none of them does (medvis_raycast_overlays.glsl)
#endif
        )
        {
          MEDVIS_COUNT(MEDVIS_WORK_LEAPS);
#ifdef MEDVIS_LEAP_TAKES_LAST
          // Leap: the loop's ++i goes on with the first sample beyond the brick, after taking
          // the last sample inside it.
          i = firstIndexAfter(sExit, sStart, g_ds, g_jitter, i + 1) - 1;
          s = sampleAt(i, sStart, sEnd, g_ds, g_jitter);
#else
          if (sExit >= sEnd)
          {
            break; // the segment ends inside the brick
          }
          // Leap: the loop's ++i goes on with the first sample beyond the brick.
          i = firstIndexAfter(sExit, sStart, g_ds, g_jitter, i + 1) - 1;
          continue;
#endif
        }
        else
        {
          brickEnd = sExit;
        }
      }
#endif
      MEDVIS_COUNT(MEDVIS_WORK_SAMPLES);
      if (!blendSample(i, s, sStart, sEnd))
      {
        break;
      }
#if MEDVIS_SAMPLES_EXIT
      if (s >= sEnd)
      {
        break;
      }
#endif
    }
  }
  MEDVIS_COUNT(MEDVIS_WORK_RAYS);
  workFlush();
  blendEnd();
}
