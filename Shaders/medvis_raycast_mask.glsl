// medvis_raycast_mask.glsl: masks and label maps (MEDVIS_MASK; vtkMedVisMask.h defines them, the
// reference raycaster implements the same in double). The label at a sample (maskLabel: the
// nearest voxel's, or with MEDVIS_MASK_SMOOTH the label whose trilinearly interpolated
// indicator is largest among the 8 voxels around the sample), and the classification with it
// (MEDVIS_CLASSIFY, used by the composite blend in place of classify()). Joined into
// medvis_raycast_fs.glsl at its tag MEDVIS::Mask.
//
// Cost per sample: one integer texel fetch (nearest), or one 4-texel gather and 64 comparisons
// (sub-voxel boundaries: the mask texture's texels hold z pairs, so the gather of one slice
// gives all 8 corners; 8 texel fetches where GL_ARB_texture_gather is missing; no loops: see
// maskLabel); a label map classifies every sample with one fetch of the label table, whose row
// 0 is the property's table (and the property's table too at a blend factor below 1, variant
// MEDVIS_LABEL_MIX). A brick of one label (label-aware leaping) gives the label without a
// fetch on a GPU whose lanes branch together; llvmpipe runs both sides of every branch with
// masks (measured on the whole-body CT: the shortcut saved nothing there, and neither did a
// flag per cell "one label throughout", nor a loop of zero iterations around the vote), so on
// llvmpipe what counts is the fetches every sample takes. Measured on the whole-body CT with
// ct-labels (A/B in one process, CPU time; bench/results/perf.md has the coordinator's runs):
// 8 texel fetches cost about three times two gathers; one gather of pairs in place of two, and
// one table fetch in place of two, each took a clear part off the frame; what is left of a
// label map's cost on llvmpipe is, in this order, the one mask fetch per sample (an integer
// fetch at a constant address already costs most of one at the real one: the instruction, not
// the memory), the extra label-set fetch per brick look-up of label-aware leaping, and the
// vote's comparisons (the least). Not tried: labels in the volume's texture (a 3D texture has
// no gather, and a filtered fetch mixes the labels).

#ifdef MEDVIS_MASK
uniform usampler2DArray in_mask; // labels (binary: 0 outside), native 8/16-bit integers, layer = z
uniform vec3 in_maskScale;   // texture position -> mask index: p * in_maskScale + in_maskOffset
uniform vec3 in_maskOffset;
uniform vec3 in_maskDims;    // voxels along each axis
uniform float in_maskBlend;  // MaskBlendFactor
#ifdef MEDVIS_MASK_SMOOTH
// With smooth boundaries each texel holds a z pair (vtkMedVisMaskTexture): the label of its
// own voxel in the low in_maskPairShift bits (8 or 16), of the voxel above it (z + 1, the last
// slice: itself) in the bits above.
uniform int in_maskPairShift;
#define MEDVIS_MASK_LOW(v) ((v) & ((1u << uint(in_maskPairShift)) - 1u))
#define MEDVIS_MASK_HIGH(v) ((v) >> uint(in_maskPairShift))
#else
#define MEDVIS_MASK_LOW(v) (v)
#endif
#ifdef MEDVIS_MASK_LABELS
uniform sampler2D in_labelTable; // row L: label L's colour and opacity over t in [0, 1]
uniform int in_labelRows;
#endif

// A stored value as a label: itself (label maps), or 1 inside and 0 outside (binary masks).
#ifdef MEDVIS_MASK_LABELS
#define MEDVIS_MASK_VALUE(v) (v)
#else
#define MEDVIS_MASK_VALUE(v) ((v) != 0u ? 1u : 0u)
#endif

uint maskValueAt(ivec3 i)
{
  return MEDVIS_MASK_VALUE(
    MEDVIS_MASK_LOW(texelFetch(in_mask, clamp(i, ivec3(0), ivec3(in_maskDims) - 1), 0).r));
}

#if defined(MEDVIS_MASK_BRICKS) && defined(MEDVIS_LEAP)
// The label set of the brick the loop last looked up (medvis_raycast_bricks.glsl sets it), which
// holds the sample being classified: every label its samples can read, so a brick of one label
// (bit 31 stands for several) gives every sample's label without a fetch. Most samples of a
// segmentation lie in such bricks.
uint g_brickLabels = 0u;
#endif

// The label at texture position p.
uint maskLabel(vec3 p)
{
#if defined(MEDVIS_MASK_BRICKS) && defined(MEDVIS_LEAP)
  if (g_brickLabels != 0u && (g_brickLabels & (g_brickLabels - 1u)) == 0u &&
    g_brickLabels != 0x80000000u)
  {
    // One bit: its index (exact: log2 of a power of two below 2^31).
    uint only = uint(log2(float(g_brickLabels)) + 0.5);
#ifdef MEDVIS_MASK_LABELS
    return only;
#else
    return only != 0u ? 1u : 0u;
#endif
  }
#endif
  vec3 x = clamp(p * in_maskScale + in_maskOffset, vec3(0.0), in_maskDims - 1.0);
#ifdef MEDVIS_MASK_SMOOTH
  // Written out without loops: Mesa's llvmpipe ends the loops of a shader invocation after
  // 65535 iterations in all, and 8 + 64 loop iterations per sample used that budget up on long
  // rays at fine steps (the march itself then stopped early). The same corners (x fastest, the
  // order of vtkMedVisMask.h), weights and sums, in the same order, as the loop would give.
  vec3 f0 = floor(x);
  vec3 w = x - f0;
  vec3 v = vec3(1.0) - w;
  ivec3 i0 = ivec3(f0);
#ifdef GL_ARB_texture_gather
  // The 8 corners in one gather of slice i0.z, whose texels hold the z pairs (texture
  // coordinates on the shared corner of the 2x2 footprint: exactly between texel centres i0
  // and i0 + 1; edges clamp like maskValueAt). Gather order: (0,1) (1,1) (1,0) (0,0) in (x, y).
  // On llvmpipe the fetches are what the vote costs: two gathers (one per slice) cost about a
  // third of 8 fetches, and one gather of pairs less again (the comparisons little).
  vec2 g = (vec2(i0.xy) + 1.0) / in_maskDims.xy;
  uvec4 s = textureGather(in_mask, vec3(g, float(i0.z)));
  uint l0 = MEDVIS_MASK_VALUE(MEDVIS_MASK_LOW(s.w));
  uint l1 = MEDVIS_MASK_VALUE(MEDVIS_MASK_LOW(s.z));
  uint l2 = MEDVIS_MASK_VALUE(MEDVIS_MASK_LOW(s.x));
  uint l3 = MEDVIS_MASK_VALUE(MEDVIS_MASK_LOW(s.y));
  uint l4 = MEDVIS_MASK_VALUE(MEDVIS_MASK_HIGH(s.w));
  uint l5 = MEDVIS_MASK_VALUE(MEDVIS_MASK_HIGH(s.z));
  uint l6 = MEDVIS_MASK_VALUE(MEDVIS_MASK_HIGH(s.x));
  uint l7 = MEDVIS_MASK_VALUE(MEDVIS_MASK_HIGH(s.y));
#else
  uint l0 = maskValueAt(i0);
  uint l1 = maskValueAt(i0 + ivec3(1, 0, 0));
  uint l2 = maskValueAt(i0 + ivec3(0, 1, 0));
  uint l3 = maskValueAt(i0 + ivec3(1, 1, 0));
  uint l4 = maskValueAt(i0 + ivec3(0, 0, 1));
  uint l5 = maskValueAt(i0 + ivec3(1, 0, 1));
  uint l6 = maskValueAt(i0 + ivec3(0, 1, 1));
  uint l7 = maskValueAt(i0 + ivec3(1, 1, 1));
#endif
  float w0 = v.x * v.y * v.z;
  float w1 = w.x * v.y * v.z;
  float w2 = v.x * w.y * v.z;
  float w3 = w.x * w.y * v.z;
  float w4 = v.x * v.y * w.z;
  float w5 = w.x * v.y * w.z;
  float w6 = v.x * w.y * w.z;
  float w7 = w.x * w.y * w.z;
#define MEDVIS_LABEL_WEIGHT(l)                                                                    \
  ((l0 == (l) ? w0 : 0.0) + (l1 == (l) ? w1 : 0.0) + (l2 == (l) ? w2 : 0.0) +                      \
    (l3 == (l) ? w3 : 0.0) + (l4 == (l) ? w4 : 0.0) + (l5 == (l) ? w5 : 0.0) +                     \
    (l6 == (l) ? w6 : 0.0) + (l7 == (l) ? w7 : 0.0))
  uint best = l0;
  float bestWeight = MEDVIS_LABEL_WEIGHT(l0);
#define MEDVIS_LABEL_CANDIDATE(l)                                                                 \
  {                                                                                               \
    float sum = MEDVIS_LABEL_WEIGHT(l);                                                           \
    if (sum > bestWeight)                                                                         \
    {                                                                                             \
      bestWeight = sum;                                                                           \
      best = (l);                                                                                 \
    }                                                                                             \
  }
  MEDVIS_LABEL_CANDIDATE(l1)
  MEDVIS_LABEL_CANDIDATE(l2)
  MEDVIS_LABEL_CANDIDATE(l3)
  MEDVIS_LABEL_CANDIDATE(l4)
  MEDVIS_LABEL_CANDIDATE(l5)
  MEDVIS_LABEL_CANDIDATE(l6)
  MEDVIS_LABEL_CANDIDATE(l7)
#undef MEDVIS_LABEL_CANDIDATE
#undef MEDVIS_LABEL_WEIGHT
  return best;
#else
  return maskValueAt(ivec3(floor(x + 0.5)));
#endif
}

// Label rows' extras (vtkMedVisMask.h), each only in the variants that use it:
// MEDVIS_LABEL_OUTSIDE: a label row's values outside the window, resolved per row on the CPU
// (the mapper's Below/Above overrides, 0 where the row's function does not clamp, else its end
// entry): one fetch for a sample outside the window, none inside it.
// MEDVIS_LABEL_GO: label gradient opacity. classifyMasked records the sample's label and the
// label's share f * a_label of the mixed opacity; the blend mode then weighs the property's
// share with row 0 (the property's gradient opacity, or 1) and the label's with its own row:
// two filtered fetches per visible sample.
#ifdef MEDVIS_LABEL_OUTSIDE
uniform sampler2D in_labelOutside;   // row L: (below, above) the window, RGBA, nearest
uniform vec2 in_labelOutsideOpacity; // the largest row opacity below (x) and above (y) it

vec4 labelOutside(vec4 own, float t, uint label)
{
  if (t < 0.0)
  {
    return texelFetch(in_labelOutside, ivec2(0, int(label)), 0);
  }
  if (t > 1.0)
  {
    return texelFetch(in_labelOutside, ivec2(1, int(label)), 0);
  }
  return own;
}
// For leaping (medvis_raycast_bricks.glsl): what a label row can add over a brick's range tr
// beyond its entries (conservative: the largest row's).
#define MEDVIS_LABEL_OUTSIDE_VISIBLE(tr)                                                          \
  (((tr).x < 0.0 ? in_labelOutsideOpacity.x : 0.0) + ((tr).y > 1.0 ? in_labelOutsideOpacity.y : 0.0))
#else
#define labelOutside(own, t, label) (own)
#define MEDVIS_LABEL_OUTSIDE_VISIBLE(tr) 0.0
#endif

#ifdef MEDVIS_LABEL_GO
uniform sampler2D in_labelGradient;  // row L: label L's factor over |g| in [0, domain]
uniform float in_labelGradientScale; // |g| -> [0, 1] along a row
uint g_sampleLabel = 0u;             // the label of the sample classifyMasked classified last
float g_labelShare = 0.0;            // ... and its label row's share of the opacity
#define MEDVIS_LABEL_BEGIN(label)                                                                 \
  g_sampleLabel = (label);                                                                        \
  g_labelShare = 0.0
#define MEDVIS_LABEL_SHARE(own) g_labelShare = in_maskBlend * (own).a

// Opacity a of the sample classifyMasked classified last, with gradient g (functions' units
// after in_labelGradientScale): (a - share) * go_0(|g|) + share * go_label(|g|).
float labelGradientOpacity(float a, vec3 g)
{
  float rows = float(in_labelRows);
  float x = clamp(length(g) * in_labelGradientScale, 0.0, 1.0) *
      (float(MEDVIS_GRADIENT_TABLE_SIZE) - 1.0) / float(MEDVIS_GRADIENT_TABLE_SIZE) +
    0.5 / float(MEDVIS_GRADIENT_TABLE_SIZE);
  float property = texture(in_labelGradient, vec2(x, 0.5 / rows)).r;
  float own = g_labelShare > 0.0
    ? texture(in_labelGradient, vec2(x, (float(g_sampleLabel) + 0.5) / rows)).r
    : 0.0;
  return max(a - g_labelShare, 0.0) * property + g_labelShare * own;
}
#else
#define MEDVIS_LABEL_BEGIN(label)
#define MEDVIS_LABEL_SHARE(own)
#endif

// Colour and opacity of window-normalised value t at texture position p, with the mask.
vec4 classifyMasked(float t, vec3 p)
{
  uint label = maskLabel(p);
  MEDVIS_LABEL_BEGIN(label);
#ifdef MEDVIS_MASK_LABELS
  // One table fetch per sample whatever its label: row 0 of the label table is the property's
  // own table (vtkMedVisMask.h), so label 0 and labels without a row read it there, with the
  // property's window overrides, and in_table is not read at all (llvmpipe runs both sides of a
  // branch: a fetch on either side is paid by every sample).
  bool labelled = label != 0u && int(label) < in_labelRows;
  vec2 at = vec2(clamp(t, 0.0, 1.0) * in_tableMap.x + in_tableMap.y,
    (float(labelled ? label : 0u) + 0.5) / float(in_labelRows));
  vec4 entry = texture(in_labelTable, at);
  if (!labelled)
  {
    return windowOverrides(entry, t);
  }
  vec4 own = labelOutside(entry, t, label);
  MEDVIS_LABEL_SHARE(own);
#ifdef MEDVIS_LABEL_MIX
  // A blend factor below 1 keeps some of the property's table: a second fetch, only in this
  // variant (vtkMedVisRenderRequest decides it from MaskBlendFactor).
  return mix(classify(t), own, in_maskBlend);
#else
  return own;
#endif
#else
  vec4 c = classify(t);
  if (label == 0u)
  {
    c.a *= 1.0 - in_maskBlend;
  }
  return c;
#endif
}
#define MEDVIS_CLASSIFY(t, p) classifyMasked(t, p)
#else
#define MEDVIS_CLASSIFY(t, p) classify(t)
#endif

// Labels with a colour / scalar-opacity function of their own: bit L % 32 of word L / 32 (labels
// 0..255), for dependent RGBA data and 2D transfer functions (vtkMedVisMask.h).
#if defined(MEDVIS_MASK_LABELS) &&                                                               \
  ((defined(MEDVIS_COMPONENTS) && defined(MEDVIS_DEPENDENT) && MEDVIS_COMPONENTS == 4) ||         \
    (defined(MEDVIS_TF2D) && !defined(MEDVIS_COMPONENTS)))
uniform int in_labelOwnColor[8];
uniform int in_labelOwnOpacity[8];
#define MEDVIS_LABEL_OWNS(bits, label) (((bits[(label) >> 5u] >> int((label)&31u)) & 1) != 0)
#endif

#if defined(MEDVIS_MASK_LABELS) && defined(MEDVIS_TF2D) && !defined(MEDVIS_COMPONENTS)
// 2D transfer functions (composite, one component; vtkMedVisMask.h): the table's colour and
// opacity c of the sample (window-normalised t) at p, with its label: a label L > 0 with a row
// gives (1 - f) * c + f * own, own its own colour and scalar opacity where it has them, else
// c's; one label-table fetch. Records the label's share for label gradient opacity.
vec4 classify2DMasked(vec4 c, float t, vec3 p)
{
  uint label = maskLabel(p);
  MEDVIS_LABEL_BEGIN(label);
  if (label == 0u || int(label) >= in_labelRows)
  {
    return c;
  }
  vec2 at = vec2(clamp(t, 0.0, 1.0) * in_tableMap.x + in_tableMap.y,
    (float(label) + 0.5) / float(in_labelRows));
  vec4 l = labelOutside(texture(in_labelTable, at), t, label);
  vec4 own = vec4(MEDVIS_LABEL_OWNS(in_labelOwnColor, label) ? l.rgb : c.rgb,
    MEDVIS_LABEL_OWNS(in_labelOwnOpacity, label) ? l.a : c.a);
  MEDVIS_LABEL_SHARE(own);
  return in_maskBlend < 1.0 ? mix(c, own, in_maskBlend) : own;
}
#define MEDVIS_CLASSIFY_2D(c, t, p) classify2DMasked(c, t, p)
#else
#define MEDVIS_CLASSIFY_2D(c, t, p) (c)
#endif

// Label maps over several components, composite (vtkMedVisMask.h): a sample of label L > 0 (with
// a row) reads table row 0 (independent: component 0's; dependent: the one row, at the colour and
// the opacity component) as (1 - f) * row_0(t) + f * label_L(t), the other rows as they are;
// medvis_raycast_components.glsl records the sample's label (MEDVIS_COMPONENT_LABEL) before it
// looks its rows up (MEDVIS_LABEL_ROW). Dependent RGBA (4 components): a label with a colour
// function of its own colours the sample by it, read at the opacity component's value, in place
// of the direct RGB (MEDVIS_LABEL_DIRECT, mixed by f; the last label row fetched, no new fetch).
// Label gradient opacity: the row-0 lookup records the label's share f * a_L of the opacity
// (MEDVIS_LABEL_GO's g_labelShare) for labelGradientOpacity, which the component's surface then
// applies in place of its own gradient opacity (dependent: the share of the opacity lookup, kept
// over the colour lookup by MEDVIS_LABEL_KEEP_SHARE / MEDVIS_LABEL_RESTORE_SHARE).
#if defined(MEDVIS_MASK_LABELS) && defined(MEDVIS_COMPONENTS)
uint g_componentLabel = 0u;
vec4 g_labelEntry = vec4(0.0); // the label row's entry of the last labelled row-0 lookup
#define MEDVIS_COMPONENT_LABEL(p)                                                                 \
  g_componentLabel = maskLabel(p);                                                                \
  MEDVIS_LABEL_BEGIN(g_componentLabel)

vec4 labelRow(int row, vec4 own, float t)
{
  uint label = g_componentLabel;
  if (row != 0 || label == 0u || int(label) >= in_labelRows)
  {
    return own;
  }
  vec2 at = vec2(clamp(t, 0.0, 1.0) * in_tableMap.x + in_tableMap.y,
    (float(label) + 0.5) / float(in_labelRows));
  vec4 l = labelOutside(texture(in_labelTable, at), t, label);
  g_labelEntry = l;
  MEDVIS_LABEL_SHARE(l);
  return in_maskBlend < 1.0 ? mix(own, l, in_maskBlend) : l;
}
#define MEDVIS_LABEL_ROW(row, c, t) labelRow(row, c, t)

#if defined(MEDVIS_DEPENDENT) && MEDVIS_COMPONENTS == 4
// The direct RGB of a sample whose opacity lookup (the row-0 lookup just made) saw its label.
vec3 labelDirect(vec3 rgb)
{
  uint label = g_componentLabel;
  if (label == 0u || int(label) >= in_labelRows || !MEDVIS_LABEL_OWNS(in_labelOwnColor, label))
  {
    return rgb;
  }
  return in_maskBlend < 1.0 ? mix(rgb, g_labelEntry.rgb, in_maskBlend) : g_labelEntry.rgb;
}
#define MEDVIS_LABEL_DIRECT(rgb) labelDirect(rgb)
#endif
#ifdef MEDVIS_LABEL_GO
#define MEDVIS_LABEL_KEEP_SHARE float keptShare = g_labelShare
#define MEDVIS_LABEL_RESTORE_SHARE g_labelShare = keptShare
#endif
#else
#define MEDVIS_COMPONENT_LABEL(p)
#define MEDVIS_LABEL_ROW(row, c, t) (c)
#endif
#ifndef MEDVIS_LABEL_DIRECT
#define MEDVIS_LABEL_DIRECT(rgb) (rgb)
#endif
#ifndef MEDVIS_LABEL_KEEP_SHARE
#define MEDVIS_LABEL_KEEP_SHARE
#define MEDVIS_LABEL_RESTORE_SHARE
#endif

// Binary masks in the other modes (vtkMedVisMask.h): where a mode sums its samples (average,
// additive, DRR, and composite's opacity from a 2D transfer function) a sample outside weighs
// 1 - MaskBlendFactor (0 at VTK's default 1: left out, VTK's meaning); where a sample counts
// whole (MIP, MinIP, an isosurface crossing, the slice point) one outside is left out, whatever
// the factor. Label maps reach no mode but composite (refused before).
#if defined(MEDVIS_MASK) && !defined(MEDVIS_MASK_LABELS)
#define MEDVIS_MASK_WEIGHT(p) (maskLabel(p) != 0u ? 1.0 : 1.0 - in_maskBlend)
#define MEDVIS_MASK_KEEPS(p) (maskLabel(p) != 0u)
// Multi-component composite (medvis_raycast_components.glsl), whose sample is an optical depth
// sigma per unit distance: the opacity per unit distance 1 - exp(-sigma) weighed as above, as
// one component's is (vtkMedVisMask.h), back to an optical depth.
float maskSigma(float sigma, vec3 p)
{
  float w = MEDVIS_MASK_WEIGHT(p);
  return w >= 1.0 ? sigma : (w > 0.0 ? -log(max(1.0 - w * (1.0 - exp(-sigma)), 1e-30)) : 0.0);
}
#define MEDVIS_MASK_SIGMA(sigma, p) maskSigma(sigma, p)
#else
#define MEDVIS_MASK_WEIGHT(p) 1.0
#define MEDVIS_MASK_KEEPS(p) true
#define MEDVIS_MASK_SIGMA(sigma, p) (sigma)
#endif
