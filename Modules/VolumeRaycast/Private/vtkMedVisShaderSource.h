// The raycaster's GLSL, assembled for one shader variant, and the constants C++ and GLSL share.
//
// What it does: returns the vertex shader and, for a variant's `#define` lines, the fragment
// shader with every shared constant below injected as a define, so no number is typed in both
// languages. What it does not: compile anything (vtkMedVisRaycastProgram does) or decide the
// variant (the mapper does). Cost: string work once per new variant.
#ifndef vtkMedVisShaderSource_h
#define vtkMedVisShaderSource_h

#include <string>

namespace medvis
{
namespace raycast
{
// Entries of the colour/opacity table (and of the visibility prefix built from it).
constexpr int TableSize = 4096;
// Entries of a gradient-opacity table (over |gradient| from 0 to the function's last node).
constexpr int GradientTableSize = 1024;
// Clip planes are stored in rows of this many texels (a power of two: the shader finds row and
// column with a mask and a shift). Any plane count fits as long as rows fit the texture height.
constexpr int PlaneRowShift = 10;
constexpr int PlaneRow = 1 << PlaneRowShift;
// A light's kind in the shader's per-light layout (z of in_lightConeExponentPositional).
constexpr int LightDirectional = 0;
constexpr int LightPositional = 1;
constexpr int LightHeadlight = 2; // shines along each ray, from the eye
// x of that layout for a light without a cone: below every cosine.
constexpr int LightNoCone = -2;
// What the proxy pass writes where no face crossed a pixel's ray (vtkMedVisBrickProxy): above
// every ray parameter, below float's maximum so that it survives MIN blending exactly.
constexpr float ProxyNone = 3.0e38f;
}

// The vertex shader (a full-viewport quad).
const char* RaycastVertexShader();

// The fragment shader for one variant: `variantDefines` holds its `#define MEDVIS_...` lines.
std::string RaycastFragmentShader(const std::string& variantDefines);

// The proxy pass's shaders (vtkMedVisBrickProxy), with their constants injected.
std::string ProxyVertexShader();
std::string ProxyFragmentShader();

// Resolves the VTK tags our shaders use (`//VTK::System::Dec`, `//VTK::Output::Dec`,
// gl_FragData[0]) for a program VTK's cache did not write; returns the number of fragment
// outputs to give vtkShaderProgram::SetNumberOfOutputs.
unsigned int ResolveVTKTags(std::string& vertex, std::string& fragment);
}

#endif
