//VTK::System::Dec
// medvis_upscale_fs.glsl: draws the ray pass's offscreen target (vtkMedVisOffscreenTarget) into
// the window, stretched over the renderer's viewport. The target holds one ray per grid pixel,
// its texel centres on the rays' NDC positions, so the linear filter is the bilinear upscale of
// the rays; the colour is premultiplied and blended "over" by the GL state (as the ray pass is).
// The depth (written only where the depth test is on: isosurfaces) is the bilinear blend of the
// four texels the colour lookup reads where all four hold a surface, else the nearest of those
// that do: the upscaled silhouette (partly covered pixels) keeps a surface's depth instead of 1.
//VTK::Output::Dec

in vec2 texCoord; // [0,1] across the viewport (the quad spans it)
uniform sampler2D in_color;
uniform sampler2D in_depth;

void main()
{
  gl_FragData[0] = texture(in_color, texCoord);
  ivec2 size = textureSize(in_depth, 0);
  vec2 p = texCoord * vec2(size) - 0.5;
  ivec2 base = ivec2(floor(p));
  vec2 f = p - vec2(base);
  float nearest = 1.0;
  float blended = 0.0;
  int hits = 0;
  for (int k = 0; k < 4; ++k)
  {
    ivec2 corner = ivec2(k & 1, k >> 1);
    float z = texelFetch(in_depth, clamp(base + corner, ivec2(0), size - 1), 0).r;
    vec2 w = mix(1.0 - f, f, vec2(corner));
    blended += w.x * w.y * z;
    hits += z < 1.0 ? 1 : 0;
    nearest = min(nearest, z);
  }
  gl_FragDepth = hits == 4 ? blended : nearest;
}
