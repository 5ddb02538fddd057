// medvis_raycast_components.glsl: multi-component data (MEDVIS_COMPONENTS 2..4, one 2-4 channel
// texture in the scalars' native precision): each component's window-normalised value
// (sampleTs), its table row (lookupRow) or, composite with MEDVIS_TF2D, its 2D table (lookup2D),
// and the blend modes of such data
// (MEDVIS_BLEND_Components<mode>: composite, MIP, MinIP, average, additive), as
// Private/vtkMedVisComponents.h defines them (the reference raycaster computes the same in
// double). MEDVIS_DEPENDENT: IndependentComponents off (2: colour + opacity, 4: RGB + opacity,
// one table row). One blend mode of the ray loop in medvis_raycast_fs.glsl (the blend*
// functions it calls are described there). Joined in at its tag MEDVIS::Blend. Variants without
// MEDVIS_COMPONENTS compile none of it.

#ifdef MEDVIS_COMPONENTS
#ifdef MEDVIS_DEPENDENT
#define MEDVIS_TABLE_ROWS 1
#else
#define MEDVIS_TABLE_ROWS MEDVIS_COMPONENTS
#endif
uniform sampler2D in_tables;          // row r: TableSize RGBA entries, t in [0,1] end to end
uniform vec4 in_componentShift;       // per component: encoding offset - window lo (data units)
uniform vec4 in_componentInvWidth;    // per component: 1 / window width
uniform vec4 in_componentWeight;      // vtkVolumeProperty::GetComponentWeight (independent)
uniform vec4 in_componentSigmaScale;  // u0 / u_i: optical depth in component 0's unit distance
uniform vec4 in_componentStep;        // step / u_i (additive)
uniform vec4 in_componentAverageLo;   // AverageIPScalarRange in each component's t
uniform vec4 in_componentAverageHi;

// An optical depth that makes any step opaque (a component of opacity 1).
#define MEDVIS_OPAQUE_SIGMA 1e30

// Window-normalised value of every component at texture position p (unused channels: junk,
// never read).
vec4 sampleTs(vec3 p)
{
  return (sampleVolume(p) * in_valueToT.x + in_componentShift) * in_componentInvWidth;
}

#ifdef MEDVIS_WINDOW_OVERRIDES
uniform vec4 in_rowBelowMask[4]; // per row: 1 where in_belowValue replaces the end value
uniform vec4 in_rowAboveMask[4];
#endif

// Colour (not premultiplied) and opacity per unit distance of t through table row `row`
// (classify()'s rule, per row).
vec4 lookupRow(int row, float t)
{
  vec4 c = texture(in_tables,
    vec2(clamp(t, 0.0, 1.0) * in_tableMap.x + in_tableMap.y,
      (float(row) + 0.5) / float(MEDVIS_TABLE_ROWS)));
#ifdef MEDVIS_WINDOW_OVERRIDES
  if (t < 0.0)
  {
    c = mix(c, in_belowValue, in_rowBelowMask[row]);
  }
  else if (t > 1.0)
  {
    c = mix(c, in_aboveValue, in_rowAboveMask[row]);
  }
#endif
  return MEDVIS_LABEL_ROW(row, c, t); // a label map's row (medvis_raycast_mask.glsl)
}

#if defined(MEDVIS_TF2D) && defined(MEDVIS_BLEND_ComponentsComposite)
// 2D transfer functions, one per table row (Private/vtkMedVisTransferFunction2D.h): the tables
// stacked in one texture; colour and opacity per unit distance of table k at x = t and
// y = |gradient of component c| / in_tf2dGradientMax[c] (independent: c = k; dependent: table 0,
// the opacity component's gradient), both clamped to [0, 1], bilinear between texel centres.
uniform sampler2D in_tf2d;
uniform vec4 in_tf2dComponentMap[4]; // per table: (x scale, y scale, x offset, y offset)
uniform vec4 in_tf2dGradientMax;     // per component: the top of its |g| axis (follows its window)

vec4 lookup2D(int k, float t, float y)
{
  vec2 xy = clamp(vec2(t, y), 0.0, 1.0);
  return texture(in_tf2d, xy * in_tf2dComponentMap[k].xy + in_tf2dComponentMap[k].zw);
}
#endif

float opticalDepth(float alpha)
{
  return alpha >= 1.0 ? MEDVIS_OPAQUE_SIGMA : -log(max(1.0 - alpha, 1e-30));
}

#ifdef MEDVIS_LEAP
// The (min, max) t of component k over the brick of the last brickAt() (medvis_raycast_bricks.glsl;
// the components lie side by side along x), sampleTs()'s very expression, so that every sample
// of the brick lies inside it; min > max: the component is NaN all over the brick.
vec2 componentBrickT(int k)
{
  vec2 mm =
    texelFetch(in_bricks, ivec3(g_brickIndex.x * MEDVIS_COMPONENTS + k, g_brickIndex.yz), 0).rg;
  if (!(mm.x <= mm.y))
  {
    return vec2(1.0, -1.0);
  }
  vec2 tr = (mm * in_valueToT.x + in_componentShift[k]) * in_componentInvWidth[k];
  return vec2(min(tr.x, tr.y), max(tr.x, tr.y));
}
#endif

#if defined(MEDVIS_LEAP) && \
  (defined(MEDVIS_BLEND_ComponentsComposite) || defined(MEDVIS_BLEND_ComponentsAdditive))
// Empty-space skipping (medvis_raycast_bricks.glsl): row r of in_visiblePrefix counts the
// entries 0..k of table row r whose opacity is not zero (rebuilt with the tables only; a window
// change moves the ranges through in_componentShift / in_componentInvWidth, no upload).
uniform sampler2D in_visiblePrefix;

// Whether any value of component k in the brick of the last brickAt() can have a non-zero
// opacity through table row `row`. Conservative by one table entry on each side (float rounding
// of t, the table's interpolation); an all-NaN component (min > max) is transparent.
bool componentBrickVisible(int k, int row)
{
  vec2 mm =
    texelFetch(in_bricks, ivec3(g_brickIndex.x * MEDVIS_COMPONENTS + k, g_brickIndex.yz), 0).rg;
  if (!(mm.x <= mm.y))
  {
    return false;
  }
  // sampleTs()'s very expression, so that every sample of the brick lies inside [t0, t1].
  vec2 tr = (mm * in_valueToT.x + in_componentShift[k]) * in_componentInvWidth[k];
  float t0 = min(tr.x, tr.y), t1 = max(tr.x, tr.y);
  int last = MEDVIS_TABLE_SIZE - 1;
  int i0 = clamp(int(floor(clamp(t0, 0.0, 1.0) * float(last))) - 1, 0, last);
  int i1 = clamp(int(ceil(clamp(t1, 0.0, 1.0) * float(last))) + 1, 0, last);
  float before = i0 > 0 ? texelFetch(in_visiblePrefix, ivec2(i0 - 1, row), 0).r : 0.0;
  float visible = texelFetch(in_visiblePrefix, ivec2(i1, row), 0).r - before;
#ifdef MEDVIS_WINDOW_OVERRIDES
  visible += (t0 < 0.0 ? in_belowValue.a * in_rowBelowMask[row].a : 0.0) +
    (t1 > 1.0 ? in_aboveValue.a * in_rowAboveMask[row].a : 0.0);
#endif
  return visible > 0.0;
}

// Whether the component reading table row 0 (independent: component 0; dependent: the opacity
// component) can be visible over the brick: with a label map (MEDVIS_MASK_BRICKS, composite) from
// the brick's label set, as for one component (medvis_raycast_bricks.glsl, brickVisibleLabels:
// row 0 is what the set's labels mix into), else from row 0 alone.
bool rowZeroBrickVisible(int k)
{
#ifdef MEDVIS_MASK_BRICKS
#ifdef MEDVIS_WINDOW_OVERRIDES
  vec2 overrides =
    vec2(in_belowValue.a * in_rowBelowMask[0].a, in_aboveValue.a * in_rowAboveMask[0].a);
#else
  vec2 overrides = vec2(0.0);
#endif
  return brickVisibleLabels(componentBrickT(k), overrides);
#else
  return componentBrickVisible(k, 0);
#endif
}

// A brick is skipped when every component that can add opacity is transparent over its own
// range under its own row and window (vtkMedVisComponents.h: independent, every component of
// weight > 0; dependent, the opacity component through row 0; a label map's rows mix into row
// 0). `tr` (component 0's) is unused.
bool blendSkipsBrick(vec2 tr)
{
#ifdef MEDVIS_MASK_BRICKS
  brickLabelsAt(); // the brick's label set, first: maskLabel() reads it for the brick's samples
#endif
#ifdef MEDVIS_DEPENDENT
  return !rowZeroBrickVisible(MEDVIS_COMPONENTS - 1);
#else
  for (int k = 0; k < MEDVIS_COMPONENTS; ++k)
  {
    if (in_componentWeight[k] > 0.0 &&
      (k == 0 ? rowZeroBrickVisible(0) : componentBrickVisible(k, k)))
    {
      return false;
    }
  }
  return true;
#endif
}
#endif

#if defined(MEDVIS_BLEND_ComponentsComposite) || defined(MEDVIS_BLEND_IsoSurface)
// Surfaces of composite and isosurface blending: each component's own gradient, material and
// gradient-opacity function (vtkMedVisComponents.h).
#if defined(MEDVIS_SHADE) || defined(MEDVIS_COMPONENT_GO) || defined(MEDVIS_LABEL_GO)
#define MEDVIS_COMPONENT_SURFACES 1
#endif
// The component a label map's rows mix into (row 0's: medvis_raycast_mask.glsl, labelRow).
#ifdef MEDVIS_DEPENDENT
#define MEDVIS_LABEL_COMPONENT (MEDVIS_COMPONENTS - 1)
#else
#define MEDVIS_LABEL_COMPONENT 0
#endif
#ifdef MEDVIS_SHADE
uniform vec4 in_componentShade;       // 1 where the component is shaded
uniform vec4 in_componentMaterial[4]; // ambient, diffuse, specular, specular power
#endif
#ifdef MEDVIS_COMPONENT_GO
uniform sampler2D in_componentGradientOpacity; // row k: factor over |g| in [0, range k]
uniform vec4 in_componentGradientOn;    // 1 where the component has a gradient opacity
uniform vec4 in_componentGradientRange; // |g| each row spans (its function's last node)
uniform vec4 in_componentGradientScale; // functions' range / window width: |g| in their units
#endif

#ifdef MEDVIS_CUT_FACES
// Composite's cut faces (medvis_raycast_composite.glsl's rule): within in_cutFace.x voxels of a
// segment's start on a clip plane, shading takes the plane's normal for every component.
bool g_onCutFace;  // the segment starts on a clip plane ...
vec3 g_cutNormal;  // ... of this normal (world space, facing the eye)
float g_indexPerS; // voxels per unit of s along the ray
bool g_cutShade;   // the current sample is shaded with g_cutNormal
#endif

#if defined(MEDVIS_COMPONENT_SURFACES) || defined(MEDVIS_TF2D)
// World-space gradient of every component at p (gradientAt's definition, per channel).
void componentGradients(vec3 p, out vec3 g[4])
{
  vec4 d[3];
  vec3 h = in_texelSize * sampleLevel(p); // (a coarser brick level's own spacing, as gradientAt)
  for (int a = 0; a < 3; ++a)
  {
    vec3 plus = p;
    vec3 minus = p;
    plus[a] = min(p[a] + h[a], in_gradientMax[a]);
    minus[a] = max(p[a] - h[a], in_gradientMin[a]);
    float span = (plus[a] - minus[a]) / in_texelSize[a]; // in voxels
    d[a] = span > 0.0 ? (sampleVolume(plus) - sampleVolume(minus)) / span : vec4(0.0);
  }
  for (int k = 0; k < 4; ++k)
  {
    g[k] = in_indexToWorldNormal * (in_valueScale * vec3(d[0][k], d[1][k], d[2][k]));
    g[k] = any(isnan(g[k])) ? vec3(0.0) : g[k];
  }
}

#endif

#ifdef MEDVIS_COMPONENT_SURFACES
// Component k's gradient opacity and shading (the single-component order: opacity first).
// With label gradient opacity the label's component takes the label rule in place of its own
// (vtkMedVisMask.h: the property's part with row 0, the property's function, the label's share
// with the label's row).
vec4 componentSurface(int k, vec4 c, vec3 g, vec3 p)
{
  bool ownGradientOpacity = true;
#ifdef MEDVIS_LABEL_GO
  if (k == MEDVIS_LABEL_COMPONENT)
  {
    c.a = labelGradientOpacity(c.a, g);
    ownGradientOpacity = false;
  }
#endif
#ifdef MEDVIS_COMPONENT_GO
  if (ownGradientOpacity && in_componentGradientOn[k] > 0.0)
  {
    float x = clamp(length(g) * in_componentGradientScale[k] / in_componentGradientRange[k], 0.0, 1.0);
    c.a *= texture(in_componentGradientOpacity,
      vec2(x * (float(MEDVIS_GRADIENT_TABLE_SIZE) - 1.0) / float(MEDVIS_GRADIENT_TABLE_SIZE) +
          0.5 / float(MEDVIS_GRADIENT_TABLE_SIZE),
        (float(k) + 0.5) / float(MEDVIS_COMPONENTS))).r;
  }
#endif
#ifdef MEDVIS_SHADE
  if (in_componentShade[k] > 0.0 && c.a > 0.0)
  {
#ifdef MEDVIS_CUT_FACES
    g = g_cutShade ? -g_cutNormal : g; // shadeWith() takes a gradient (n = -g / |g|)
#endif
    c.rgb = shadeWith(in_componentMaterial[k], c.rgb, g, p, g_toEye);
  }
#endif
  return c;
}
#endif
#endif

#ifdef MEDVIS_BLEND_IsoSurface
// Isosurface blending (medvis_raycast_isosurface.glsl's loop): the surface of one component
// (in_isoComponent, VTK 9.1's: the largest ComponentWeight), its iso values over its window
// (in_isoT), coloured by its own row, shaded with its own gradient and material, and its
// gradient opacity; the other components play no part (as in VTK).
uniform int in_isoComponent;

float isoSampleT(vec3 p)
{
  return sampleTs(p)[in_isoComponent];
}

// The t range of the surface's component over the brick (the isosurface's leap test).
vec2 isoBrickRangeT(vec2 tr)
{
#ifdef MEDVIS_LEAP
  return componentBrickT(in_isoComponent);
#else
  return tr;
#endif
}

vec4 isoSurface(float t, vec3 hit)
{
  vec4 c = lookupRow(in_isoComponent, t);
#ifdef MEDVIS_COMPONENT_SURFACES
  vec3 g[4];
  componentGradients(hit, g);
  c = componentSurface(in_isoComponent, c, g[in_isoComponent], hit);
#endif
  return c;
}
#endif

#ifdef MEDVIS_BLEND_ComponentsComposite
// Composite: colour and optical depth per unit distance (of component 0) of one sample at p.
vec4 classifyComponents(vec4 t, vec3 p)
{
  MEDVIS_COMPONENT_LABEL(p); // a label map's label at p (medvis_raycast_mask.glsl)
#ifdef MEDVIS_DEPENDENT
  float ta = t[MEDVIS_COMPONENTS - 1];
  if (MEDVIS_IS_NAN(ta))
  {
    return vec4(0.0);
  }
#ifdef MEDVIS_TF2D
  // The one 2D table, at the opacity component's gradient for both (vtkMedVisComponents.h).
  vec3 g[4];
  componentGradients(p, g);
  float y = length(g[MEDVIS_COMPONENTS - 1]) / in_tf2dGradientMax[MEDVIS_COMPONENTS - 1];
  vec4 c = vec4(0.0, 0.0, 0.0, lookup2D(0, ta, y).a);
#else
  vec4 c = vec4(0.0, 0.0, 0.0, lookupRow(0, ta).a);
#endif
  if (!(c.a > 0.0))
  {
    return vec4(0.0);
  }
#if MEDVIS_COMPONENTS == 4
  for (int k = 0; k < 3; ++k)
  {
    c[k] = MEDVIS_IS_NAN(t[k]) ? 0.0 : clamp(t[k], 0.0, 1.0); // RGB direct
  }
  c.rgb = MEDVIS_LABEL_DIRECT(c.rgb); // a label's own colour (medvis_raycast_mask.glsl)
#elif defined(MEDVIS_TF2D)
  c.rgb = MEDVIS_IS_NAN(t.x) ? vec3(0.0) : lookup2D(0, t.x, y).rgb;
#else
  // (A label's share of the opacity is the opacity lookup's, not the colour's.)
  MEDVIS_LABEL_KEEP_SHARE;
  c.rgb = MEDVIS_IS_NAN(t.x) ? vec3(0.0) : lookupRow(0, t.x).rgb;
  MEDVIS_LABEL_RESTORE_SHARE;
#endif
#ifdef MEDVIS_COMPONENT_SURFACES
#ifndef MEDVIS_TF2D
  vec3 g[4];
  componentGradients(p, g);
#endif
  c = componentSurface(MEDVIS_COMPONENTS - 1, c, g[MEDVIS_COMPONENTS - 1], p);
#endif
  return c.a > 0.0 ? vec4(c.rgb, opticalDepth(c.a)) : vec4(0.0);
#else
  // Independent: extinction sum_{w>0} sigma_i^2 / sum w_i sigma_i, emission sum w_i sigma_i c_i
  // (VTK's combination in the limit of small steps); components of opacity 1 make the sample
  // opaque, with the colour that limit gives.
  vec4 cs[MEDVIS_COMPONENTS];
  bool visible = false;
#ifdef MEDVIS_TF2D
  // 2D transfer functions: the opacity depends on the gradient, needed for every sample.
  vec3 g[4];
  componentGradients(p, g);
#endif
  for (int i = 0; i < MEDVIS_COMPONENTS; ++i)
  {
    // NaN is transparent; a weight of 0 removes the component.
#ifdef MEDVIS_TF2D
    cs[i] = MEDVIS_IS_NAN(t[i]) || in_componentWeight[i] <= 0.0
      ? vec4(0.0)
      : lookup2D(i, t[i], length(g[i]) / in_tf2dGradientMax[i]);
#else
    cs[i] = MEDVIS_IS_NAN(t[i]) || in_componentWeight[i] <= 0.0 ? vec4(0.0) : lookupRow(i, t[i]);
#endif
    visible = visible || cs[i].a > 0.0;
  }
  if (!visible)
  {
    return vec4(0.0);
  }
#ifdef MEDVIS_COMPONENT_SURFACES
#ifndef MEDVIS_TF2D
  vec3 g[4];
  componentGradients(p, g);
#endif
  for (int i = 0; i < MEDVIS_COMPONENTS; ++i)
  {
    cs[i] = cs[i].a > 0.0 ? componentSurface(i, cs[i], g[i], p) : cs[i];
  }
#endif
  float weighted = 0.0, squares = 0.0, opaque = 0.0, opaqueWeight = 0.0;
  vec3 emission = vec3(0.0), opaqueEmission = vec3(0.0);
  for (int i = 0; i < MEDVIS_COMPONENTS; ++i)
  {
    vec4 c = cs[i];
    float w = in_componentWeight[i];
    if (!(c.a > 0.0))
    {
      continue;
    }
    if (c.a >= 1.0)
    {
      opaque += 1.0;
      opaqueWeight += w;
      opaqueEmission += w * c.rgb;
      continue;
    }
    float sigma = -log(max(1.0 - c.a, 1e-30)) * in_componentSigmaScale[i];
    weighted += w * sigma;
    squares += sigma * sigma;
    emission += w * sigma * c.rgb;
  }
  if (opaque > 0.0)
  {
    return vec4(opaqueWeight * opaqueEmission / opaque, MEDVIS_OPAQUE_SIGMA);
  }
  if (!(weighted > 0.0) || !(squares > 0.0))
  {
    return vec4(0.0);
  }
  // Not clamped, as VTK's: the framebuffer clamps the pixel.
  float sigma = squares / weighted;
  return vec4(emission / sigma, sigma);
#endif
}

#define MEDVIS_SAMPLES_EXIT 1 // the exit point is a segment's last sample
vec4 g_acc;    // premultiplied colour and opacity so far
float g_kStep; // one step in opacity unit distances (component 0's)

void blendBegin()
{
  g_acc = vec4(0.0);
  g_kStep = in_stepWorld * in_invUnitDistance;
}

bool blendGoesOn()
{
  return g_acc.a <= in_ertThreshold;
}

int blendEnterSegment(float sStart)
{
#ifdef MEDVIS_CUT_FACES
  g_onCutFace = false;
  g_cutNormal = vec3(0.0);
  if (sStart > g_rayStart + 1e-6)
  {
    g_onCutFace = cutFaceAt(g_origin + sStart * g_dir, g_cutNormal);
  }
  g_indexPerS = length(g_dir * in_cutDims);
#endif
  return 0;
}

bool blendSample(int i, float s, float sStart, float sEnd)
{
  vec3 p = g_origin + s * g_dir;
#ifdef MEDVIS_CUT_FACES
  g_cutShade = g_onCutFace && (s - sStart) * g_indexPerS < in_cutFace.x;
#endif
  vec4 c = classifyComponents(sampleTs(p), p);
  c.a = c.a > 0.0 ? MEDVIS_MASK_SIGMA(c.a, p) : c.a; // a binary mask (medvis_raycast_mask.glsl)
  if (c.a > 0.0)
  {
    MEDVIS_COUNT(MEDVIS_WORK_VISIBLE);
#ifdef MEDVIS_DEPTH_OUT
    g_depthS = g_depthS < 0.0 ? s : g_depthS; // the first visible sample
#endif
    // The trapezoidal rule of medvis_raycast_composite.glsl; the opacity of the interval from
    // its optical depth (step-independent, as the single-component correction).
    float sPrev = sampleAt(i - 1, sStart, sEnd, g_ds, g_jitter);
    float sNext = sampleAt(i + 1, sStart, sEnd, g_ds, g_jitter);
    float weight = 0.5 * (sNext - sPrev) / g_ds; // in steps
    float a = 1.0 - exp(-c.a * g_kStep * weight);
    g_acc += (1.0 - g_acc.a) * vec4(c.rgb * a, a);
    if (g_acc.a > in_ertThreshold)
    {
      return false; // early ray termination
    }
  }
  return true;
}

void blendEnd()
{
  gl_FragData[0] = g_acc;
#ifdef MEDVIS_DEPTH_OUT
  writeDepth();
#endif
}
#endif

#if defined(MEDVIS_BLEND_ComponentsMaximumIntensity) || \
  defined(MEDVIS_BLEND_ComponentsMinimumIntensity) || defined(MEDVIS_BLEND_Slice)
#ifdef MEDVIS_DEPENDENT
// Dependent components, one sample's values t (vtkMedVisComponents.h,
// CombineDependentProjection): its colour (2: component 0 through row 0; 4: RGB direct) at the
// opacity of ta (the opacity component's t) through row 0, premultiplied (VTK's).
vec4 dependentPixel(float ta, vec4 t)
{
  float a = lookupRow(0, ta).a;
#if MEDVIS_COMPONENTS == 4
  vec3 rgb = vec3(0.0);
  for (int k = 0; k < 3; ++k)
  {
    rgb[k] = MEDVIS_IS_NAN(t[k]) ? 0.0 : clamp(t[k], 0.0, 1.0);
  }
#else
  vec3 rgb = MEDVIS_IS_NAN(t.x) ? vec3(0.0) : lookupRow(0, t.x).rgb;
#endif
  return min(vec4(rgb * a, a), vec4(1.0));
}
#else
// Independent components (CombineProjection): premultiplied colour sum w_i a_i c_i and opacity
// sum w_i a_i over the components found (t their values), clamped to 1 (VTK's MIP).
vec4 projectionPixel(vec4 t, vec4 found)
{
  vec4 pixel = vec4(0.0);
  for (int k = 0; k < MEDVIS_COMPONENTS; ++k)
  {
    if (found[k] > 0.0)
    {
      vec4 c = lookupRow(k, t[k]);
      pixel += in_componentWeight[k] * c.a * vec4(c.rgb, 1.0);
    }
  }
  return min(pixel, vec4(1.0));
}
#endif
#endif

#ifdef MEDVIS_BLEND_Slice
// Slices (medvis_raycast_slice.glsl's): the crossing's one sample, combined as the projections
// combine their extremes (vtkMedVisComponents.h); NaN components are transparent.
vec4 sliceColor(vec3 p)
{
  vec4 t = sampleTs(p);
#ifdef MEDVIS_DEPENDENT
  return MEDVIS_IS_NAN(t[MEDVIS_COMPONENTS - 1]) ? vec4(0.0)
                                                 : dependentPixel(t[MEDVIS_COMPONENTS - 1], t);
#else
  vec4 found = vec4(0.0);
  for (int k = 0; k < MEDVIS_COMPONENTS; ++k)
  {
    found[k] = MEDVIS_IS_NAN(t[k]) ? 0.0 : 1.0;
  }
  return projectionPixel(t, found);
#endif
}
#endif

#if defined(MEDVIS_BLEND_ComponentsMaximumIntensity) || defined(MEDVIS_BLEND_ComponentsMinimumIntensity)
// The extreme of each component along the ray (entry and exit included), each classified once
// by its own row: premultiplied colour sum w_i a_i c_i, opacity sum w_i a_i (VTK's).
#define MEDVIS_SAMPLES_EXIT 1
#ifdef MEDVIS_BLEND_ComponentsMaximumIntensity
#define MEDVIS_EXTREME_START -3.4e38
#define MEDVIS_EXTREME(a, b) max(a, b)
#else
#define MEDVIS_EXTREME_START 3.4e38
#define MEDVIS_EXTREME(a, b) min(a, b)
#endif
vec4 g_extreme;
vec4 g_found; // 1 where the component had a sample that is not NaN
#ifdef MEDVIS_DEPENDENT
// Dependent components (vtkMedVisComponents.h): the first sample whose opacity component is the
// extreme one, all its components (its colour).
vec4 g_at;
#endif

void blendBegin()
{
  g_extreme = vec4(MEDVIS_EXTREME_START);
  g_found = vec4(0.0);
#ifdef MEDVIS_DEPENDENT
  g_at = vec4(0.0);
#endif
}

bool blendGoesOn()
{
  return true;
}

int blendEnterSegment(float sStart)
{
#ifdef MEDVIS_DEPTH_OUT
  // Projections of several components: the first visible segment's entry (as average).
  g_depthS = g_depthS < 0.0 ? sStart : g_depthS;
#endif
  return 0;
}

#ifdef MEDVIS_LEAP
// Empty-space skipping, exact: a brick is leapt when none of its samples can change the running
// extremes (vtkMedVisComponents.h): every component (dependent: the opacity component, whose
// first extreme sample gives the colour; a tie does not replace it) has found a value and the
// brick's range cannot beat it, or is NaN all over the brick.
#ifdef MEDVIS_BLEND_ComponentsMaximumIntensity
#define MEDVIS_BRICK_BEATS(r, e) (r.y > e)
#else
#define MEDVIS_BRICK_BEATS(r, e) (r.x < e)
#endif
bool blendSkipsBrick(vec2 tr)
{
#ifdef MEDVIS_DEPENDENT
  vec2 r = componentBrickT(MEDVIS_COMPONENTS - 1);
  return !(r.x <= r.y) || (g_found.x > 0.0 && !MEDVIS_BRICK_BEATS(r, g_extreme.x));
#else
  for (int k = 0; k < MEDVIS_COMPONENTS; ++k)
  {
    vec2 r = componentBrickT(k);
    if (r.x <= r.y && (g_found[k] == 0.0 || MEDVIS_BRICK_BEATS(r, g_extreme[k])))
    {
      return false;
    }
  }
  return true;
#endif
}
#endif

bool blendSample(int i, float s, float sStart, float sEnd)
{
  vec3 p = g_origin + s * g_dir;
  if (!MEDVIS_MASK_KEEPS(p))
  {
    return true; // outside a binary mask: no candidate (medvis_raycast_mask.glsl)
  }
  vec4 t = sampleTs(p);
#ifdef MEDVIS_DEPENDENT
  float ta = t[MEDVIS_COMPONENTS - 1];
  if (!MEDVIS_IS_NAN(ta) && (g_found.x == 0.0 || MEDVIS_EXTREME(ta, g_extreme.x) != g_extreme.x))
  {
    g_extreme.x = ta;
    g_at = t;
    g_found.x = 1.0;
  }
#else
  for (int k = 0; k < MEDVIS_COMPONENTS; ++k)
  {
    if (!MEDVIS_IS_NAN(t[k]))
    {
      g_extreme[k] = MEDVIS_EXTREME(g_extreme[k], t[k]);
      g_found[k] = 1.0;
    }
  }
#endif
  return true;
}

void blendEnd()
{
  if (g_found == vec4(0.0))
  {
    MEDVIS_SHOWS_NOTHING();
#ifdef MEDVIS_DEPTH_OUT
    g_depthS = -1.0; // nothing shown: the depth of nothing
    writeDepth();
#endif
    return;
  }
#ifdef MEDVIS_DEPENDENT
  gl_FragData[0] = dependentPixel(g_extreme.x, g_at);
#else
  gl_FragData[0] = projectionPixel(g_extreme, g_found);
#endif
#ifdef MEDVIS_DEPTH_OUT
  writeDepth();
#endif
}
#endif

#ifdef MEDVIS_BLEND_ComponentsAverageIntensity
// Per component the mean of a_i t_i over its samples inside AverageIPScalarRange (samples up to,
// not including, the exit, as medvis_raycast_average.glsl); grey = clamp(sum w_i mean_i).
#define MEDVIS_SAMPLES_EXIT 0
vec4 g_sum;
vec4 g_count;

void blendBegin()
{
  g_sum = vec4(0.0);
  g_count = vec4(0.0);
}

bool blendGoesOn()
{
  return true;
}

int blendEnterSegment(float sStart)
{
#ifdef MEDVIS_DEPTH_OUT
  // Projections of several components: the first visible segment's entry (as average).
  g_depthS = g_depthS < 0.0 ? sStart : g_depthS;
#endif
  return 0;
}

#ifdef MEDVIS_LEAP
// Empty-space skipping, exact: a brick is leapt when none of its samples counts, i.e. every
// component's range misses its AverageIPScalarRange (dependent: component 0's, or either
// component is NaN all over the brick).
bool componentBrickMissesAverage(int k)
{
  vec2 r = componentBrickT(k);
  return !(r.x <= r.y) || r.y < in_componentAverageLo[k] || r.x > in_componentAverageHi[k];
}

bool blendSkipsBrick(vec2 tr)
{
#ifdef MEDVIS_DEPENDENT
  vec2 ra = componentBrickT(MEDVIS_COMPONENTS - 1);
  return componentBrickMissesAverage(0) || !(ra.x <= ra.y);
#else
  for (int k = 0; k < MEDVIS_COMPONENTS; ++k)
  {
    if (!componentBrickMissesAverage(k))
    {
      return false;
    }
  }
  return true;
#endif
}
#endif

bool blendSample(int i, float s, float sStart, float sEnd)
{
  vec3 p = g_origin + s * g_dir;
  vec4 t = sampleTs(p);
  float w = MEDVIS_MASK_WEIGHT(p); // a binary mask's weight (medvis_raycast_mask.glsl)
#ifdef MEDVIS_DEPENDENT
  // Component 0's value inside the range, weighted by the opacity component's opacity (VTK's).
  float t0 = t.x, ta = t[MEDVIS_COMPONENTS - 1];
  if (!MEDVIS_IS_NAN(t0) && !MEDVIS_IS_NAN(ta) && t0 >= in_componentAverageLo.x &&
    t0 <= in_componentAverageHi.x)
  {
    g_sum.x += w * lookupRow(0, ta).a * clamp(t0, 0.0, 1.0);
    g_count.x += w;
  }
#else
  for (int k = 0; k < MEDVIS_COMPONENTS; ++k)
  {
    float tk = t[k];
    if (!MEDVIS_IS_NAN(tk) && tk >= in_componentAverageLo[k] && tk <= in_componentAverageHi[k])
    {
      g_sum[k] += w * lookupRow(k, tk).a * clamp(tk, 0.0, 1.0);
      g_count[k] += w;
    }
  }
#endif
  return true;
}

void blendEnd()
{
  if (g_count == vec4(0.0))
  {
    MEDVIS_SHOWS_NOTHING();
#ifdef MEDVIS_DEPTH_OUT
    g_depthS = -1.0; // nothing shown: the depth of nothing
    writeDepth();
#endif
    return;
  }
  float grey = 0.0;
  for (int k = 0; k < MEDVIS_COMPONENTS; ++k)
  {
    grey += g_count[k] > 0.0 ? in_componentWeight[k] * g_sum[k] / g_count[k] : 0.0;
  }
  gl_FragData[0] = vec4(vec3(clamp(grey, 0.0, 1.0)), 1.0);
#ifdef MEDVIS_DEPTH_OUT
  writeDepth();
#endif
}
#endif

#ifdef MEDVIS_BLEND_ComponentsAdditive
// Per component the integral of a_i / u_i t_i along the ray, with the trapezoidal rule of
// composite (each sample stands for half of the intervals on either side, the exit point is a
// sample): second order in the step, where the single-component mode's rectangles (VTK's) are
// first order at faces the integrand does not vanish on. grey = clamp(sum w_i sum_i); a grey of
// 1 ends the ray.
#define MEDVIS_SAMPLES_EXIT 1
vec4 g_sum;

void blendBegin()
{
  g_sum = vec4(0.0);
}

bool blendGoesOn()
{
  return dot(g_sum, in_componentWeight) < 1.0;
}

int blendEnterSegment(float sStart)
{
#ifdef MEDVIS_DEPTH_OUT
  // Projections of several components: the first visible segment's entry (as average).
  g_depthS = g_depthS < 0.0 ? sStart : g_depthS;
#endif
  return 0;
}

bool blendSample(int i, float s, float sStart, float sEnd)
{
  vec3 p = g_origin + s * g_dir;
  vec4 t = sampleTs(p);
  float sPrev = sampleAt(i - 1, sStart, sEnd, g_ds, g_jitter);
  float sNext = sampleAt(i + 1, sStart, sEnd, g_ds, g_jitter);
  float steps = 0.5 * (sNext - sPrev) / g_ds * MEDVIS_MASK_WEIGHT(p); // a binary mask's weight
#ifdef MEDVIS_DEPENDENT
  // Component 0's value weighted by the opacity component's opacity (VTK's), per unit distance.
  float t0 = t.x, ta = t[MEDVIS_COMPONENTS - 1];
  if (!MEDVIS_IS_NAN(t0) && !MEDVIS_IS_NAN(ta))
  {
    g_sum.x += lookupRow(0, ta).a * in_componentStep.x * steps * clamp(t0, 0.0, 1.0);
  }
#else
  for (int k = 0; k < MEDVIS_COMPONENTS; ++k)
  {
    float tk = t[k];
    if (!MEDVIS_IS_NAN(tk))
    {
      g_sum[k] += lookupRow(k, tk).a * in_componentStep[k] * steps * clamp(tk, 0.0, 1.0);
    }
  }
#endif
  MEDVIS_COUNT(MEDVIS_WORK_VISIBLE);
  return dot(g_sum, in_componentWeight) < 1.0;
}

void blendEnd()
{
  gl_FragData[0] = vec4(vec3(clamp(dot(g_sum, in_componentWeight), 0.0, 1.0)), 1.0);
#ifdef MEDVIS_DEPTH_OUT
  writeDepth();
#endif
}
#endif
#endif
