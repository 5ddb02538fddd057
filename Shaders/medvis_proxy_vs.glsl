//VTK::System::Dec
// medvis_proxy_vs.glsl: the faces of the visible bricks (vtkMedVisBrickProxy), in texture
// space, projected with the same matrix the ray pass inverts. See medvis_proxy_fs.glsl.
in vec4 vertexTC; // xyz: corner in texture space; w: the face's outward axis, +-(1 + axis)
uniform mat4 in_textureToNdc;
out vec3 texturePosition;
flat out float outwardAxis;

void main()
{
  gl_Position = in_textureToNdc * vec4(vertexTC.xyz, 1.0);
  texturePosition = vertexTC.xyz;
  outwardAxis = vertexTC.w;
}
