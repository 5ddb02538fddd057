//VTK::System::Dec
// medvis_upscale_fs.glsl: draws the ray pass's offscreen target (vtkMedVisOffscreenTarget) into
// the window, stretched over the renderer's viewport. The target holds one ray per grid pixel,
// its texel centres on the rays' NDC positions, so the linear filter is the bilinear upscale of
// the rays; the colour is premultiplied and blended "over" by the GL state (as the ray pass is).
// The depth (written only where the depth test is on: isosurfaces) is the nearest of the four
// texels the bilinear lookup reads, so that the surface's upscaled silhouette is never behind
// what it covers.
//VTK::Output::Dec

in vec2 texCoord; // [0,1] across the viewport (the quad spans it)
uniform sampler2D in_color;
uniform sampler2D in_depth;

void main()
{
  gl_FragData[0] = texture(in_color, texCoord);
  ivec2 size = textureSize(in_depth, 0);
  ivec2 base = ivec2(floor(texCoord * vec2(size) - 0.5));
  float depth = 1.0;
  for (int k = 0; k < 4; ++k)
  {
    ivec2 q = clamp(base + ivec2(k & 1, k >> 1), ivec2(0), size - 1);
    depth = min(depth, texelFetch(in_depth, q, 0).r);
  }
  gl_FragDepth = depth;
}
