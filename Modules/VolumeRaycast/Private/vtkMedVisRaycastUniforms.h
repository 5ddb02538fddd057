/**
 * @class   vtkMedVisRaycastUniforms
 * @brief   Binds the frame's textures and sets every uniform of the raycasting program
 *          (private).
 *
 * What it does: from one vtkMedVisRenderRequest, binds exactly the textures its flags need
 * (through vtkMedVisGLResourceRegistry::Bind, so the same list is unbound after the draw) and
 * sets the uniforms: geometry, sampling, the value window (the classification's, see
 * vtkMedVisClassification.h), the lights of medvis::SetUpLighting (vtkMedVisShading.h) in the
 * shader's layout, material, gradient, clipping, skipping, blend-mode parameters.
 *
 * What it does not: decide any feature (the request did), upload textures (their stages did),
 * or draw.
 *
 * Cost: a few dozen glUniform calls per frame, as before; no GL state query.
 */
#ifndef vtkMedVisRaycastUniforms_h
#define vtkMedVisRaycastUniforms_h

#include "Private/vtkMedVisBrickGrid.h"
#include "Private/vtkMedVisVolumeTexture.h"

class vtkMedVisGLResourceRegistry;
class vtkMedVisRaycastMapper;
class vtkMedVisRenderRequest;
class vtkShaderProgram;
class vtkTextureObject;

class vtkMedVisRaycastUniforms
{
public:
  /** The GPU side of the frame, as its stages hold it (unused entries may be nullptr). */
  struct Textures
  {
    vtkTextureObject* Volume = nullptr;
    vtkTextureObject* Table = nullptr;
    vtkTextureObject* SceneDepth = nullptr;
    vtkTextureObject* Planes = nullptr;
    vtkTextureObject* GradientOpacity = nullptr;
    vtkTextureObject* Table2D = nullptr;
    vtkTextureObject* Bricks = nullptr; // the request's pyramid level
    vtkTextureObject* Prefix = nullptr;
    vtkTextureObject* Proxy = nullptr;           // the visible bricks' span per pixel
    vtkTextureObject* Mask = nullptr;            // the mask's labels (vtkMedVisMaskTexture)
    vtkTextureObject* LabelTable = nullptr;      // ... and its label table
    vtkTextureObject* LabelOutside = nullptr;    // ... its rows' values outside the window
    vtkTextureObject* LabelGradient = nullptr;   // ... its rows' gradient opacities
    double LabelGradientDomain = 1.0;            // ... over |g| in [0, domain]
    float LabelOutsideOpacity[2] = { 0.f, 0.f }; // largest row opacity below, above the window
    vtkTextureObject* LabelBricks = nullptr;     // the bricks' label sets (vtkMedVisLabelBricks)
    vtkTextureObject* LabelPrefix = nullptr;     // ... and the labels' visibility prefixes
    vtkTextureObject* ComponentTables = nullptr; // multi-component: a table row per component
    vtkTextureObject* ComponentGradientOpacity = nullptr; // ... a gradient-opacity row each
    double ComponentGradientRange[4] = { 1, 1, 1, 1 };    // |gradient| each row spans
    const medvis::BrickGrid* BrickLevel = nullptr;
    medvis::TextureEncoding Encoding; // of the volume texture as uploaded
    double TableDomain[2] = { 0.0, 1.0 };
    double TableFlat[2] = { 0.0, 1.0 }; // t of the table's flat ends (MIP and MinIP stop there)
    double GradientRange = 1.0;
  };

  /** Binds the textures the request needs and points their samplers at them. */
  static void Bind(vtkMedVisGLResourceRegistry& registry, vtkShaderProgram* program,
    const vtkMedVisRenderRequest& request, const Textures& textures);

  /** Sets every other uniform. */
  static void Set(vtkShaderProgram* program, const vtkMedVisRenderRequest& request,
    const Textures& textures, vtkMedVisRaycastMapper* mapper);
};

#endif
