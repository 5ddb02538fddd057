//VTK::System::Dec
// medvis_proxy_fs.glsl: where each pixel's ray first enters and last leaves the visible bricks
// (vtkMedVisBrickProxy). Every face on the boundary of the union of visible bricks is drawn once,
// with MIN blending into an RGBA32F target cleared to MEDVIS_PROXY_NONE. A fragment writes its
// ray parameter s (the ray pass's own: 0 on the near plane, 1 on the far plane) into
//   r: s of an entering (front) face        g: s of a leaving (back) face
//   b: -s of a leaving face                 a: -s of an entering face
// so that after all faces r, g hold the first entry and the first exit, -b, -a the last exit and
// the last entry. The ray pass reads them (medvis_raycast_fs.glsl, MEDVIS_PROXY): a ray whose
// first crossing is an exit started inside the union, one whose last crossing is an entry ends
// inside it.

//VTK::Output::Dec

uniform mat4 in_ndcToTexture; // the ray pass's matrix: rays are built the same way
uniform vec2 in_proxySize;    // pixels of the target (the viewport)
in vec3 texturePosition;
flat in float outwardAxis;

vec3 unproject(vec2 ndcXY, float ndcZ)
{
  vec4 p = in_ndcToTexture * vec4(ndcXY, ndcZ, 1.0);
  return p.xyz / p.w;
}

void main()
{
  vec2 ndcXY = gl_FragCoord.xy / in_proxySize * 2.0 - 1.0;
  vec3 origin = unproject(ndcXY, -1.0);
  vec3 dir = unproject(ndcXY, 1.0) - origin;
  float s = dot(texturePosition - origin, dir) / dot(dir, dir);
  int axis = int(abs(outwardAxis)) - 1;
  // Texture axes are the index axes scaled by positive factors: the sign of the ray's component
  // along the face's outward axis says whether the ray enters or leaves through it.
  bool entering = dir[axis] * sign(outwardAxis) < 0.0;
  gl_FragData[0] = entering ? vec4(s, MEDVIS_PROXY_NONE, MEDVIS_PROXY_NONE, -s)
                            : vec4(MEDVIS_PROXY_NONE, s, -s, MEDVIS_PROXY_NONE);
}
