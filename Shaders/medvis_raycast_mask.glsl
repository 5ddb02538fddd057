// medvis_raycast_mask.glsl: masks and label maps (MEDVIS_MASK; vtkMedVisMask.h defines them, the
// reference raycaster implements the same in double). The label at a sample (maskLabel: the
// nearest voxel's, or with MEDVIS_MASK_SMOOTH the label whose trilinearly interpolated
// indicator is largest among the 8 voxels around the sample), and the classification with it
// (MEDVIS_CLASSIFY, used by the composite blend in place of classify()). Joined into
// medvis_raycast_fs.glsl at its tag MEDVIS::Mask.
//
// Cost per sample: one integer texel fetch (nearest), or 8 fetches and 64 comparisons (smooth);
// a label map adds one fetch of the label table where the label is not 0.

#ifdef MEDVIS_MASK
uniform usampler3D in_mask;  // labels (binary: 0 outside), native 8/16-bit integers
uniform vec3 in_maskScale;   // texture position -> mask index: p * in_maskScale + in_maskOffset
uniform vec3 in_maskOffset;
uniform vec3 in_maskDims;    // voxels along each axis
uniform float in_maskBlend;  // MaskBlendFactor
#ifdef MEDVIS_MASK_LABELS
uniform sampler2D in_labelTable; // row L: label L's colour and opacity over t in [0, 1]
uniform int in_labelRows;
#endif

uint maskValueAt(ivec3 i)
{
  uint v = texelFetch(in_mask, clamp(i, ivec3(0), ivec3(in_maskDims) - 1), 0).r;
#ifdef MEDVIS_MASK_LABELS
  return v;
#else
  return v != 0u ? 1u : 0u;
#endif
}

// The label at texture position p.
uint maskLabel(vec3 p)
{
  vec3 x = clamp(p * in_maskScale + in_maskOffset, vec3(0.0), in_maskDims - 1.0);
#ifdef MEDVIS_MASK_SMOOTH
  vec3 f0 = floor(x);
  vec3 w = x - f0;
  ivec3 i0 = ivec3(f0);
  uint labels[8];
  float weights[8];
  for (int c = 0; c < 8; ++c)
  {
    ivec3 o = ivec3(c & 1, (c >> 1) & 1, c >> 2);
    labels[c] = maskValueAt(i0 + o);
    vec3 wc = mix(vec3(1.0) - w, w, vec3(o));
    weights[c] = wc.x * wc.y * wc.z;
  }
  uint best = labels[0];
  float bestWeight = -1.0;
  for (int c = 0; c < 8; ++c)
  {
    float sum = 0.0;
    for (int d = 0; d < 8; ++d)
    {
      sum += labels[d] == labels[c] ? weights[d] : 0.0;
    }
    if (sum > bestWeight)
    {
      bestWeight = sum;
      best = labels[c];
    }
  }
  return best;
#else
  return maskValueAt(ivec3(floor(x + 0.5)));
#endif
}

// Colour and opacity of window-normalised value t at texture position p, with the mask.
vec4 classifyMasked(float t, vec3 p)
{
  vec4 c = classify(t);
  uint label = maskLabel(p);
#ifdef MEDVIS_MASK_LABELS
  if (label != 0u && int(label) < in_labelRows)
  {
    vec2 at = vec2(clamp(t, 0.0, 1.0) * in_tableMap.x + in_tableMap.y,
      (float(label) + 0.5) / float(in_labelRows));
    c = mix(c, texture(in_labelTable, at), in_maskBlend);
  }
#else
  if (label == 0u)
  {
    c.a *= 1.0 - in_maskBlend;
  }
#endif
  return c;
}
#define MEDVIS_CLASSIFY(t, p) classifyMasked(t, p)
#else
#define MEDVIS_CLASSIFY(t, p) classify(t)
#endif
