/**
 * @class   vtkMedVisLookupTexture
 * @brief   One small float lookup texture (1D or 2D) and what it was built from (private).
 *
 * What it does: the one set-up sequence for the mapper's lookup textures (colour/opacity table,
 * visibility prefix, gradient-opacity table, 2D transfer function, clip planes): clamp-to-edge
 * wrapping, nearest or linear filtering, a float internal format, a 1D or 2D upload; and the
 * change tracking VTK's way: the key it was built from (source objects by identity and their
 * MTime against the build time, an integer variant, and optionally values compared exactly),
 * so NeedsUpload() says whether the frame must rebuild it. Domain holds the value range the
 * table spans, for the uniforms.
 *
 * What it does not: compute the texels (the stage that fills it does), report errors (Upload
 * returns false), or choose a texture unit (vtkMedVisGLResourceRegistry::Bind).
 *
 * Cost: a few comparisons per frame; one upload of width x height x components floats when the
 * key changes.
 */
#ifndef vtkMedVisLookupTexture_h
#define vtkMedVisLookupTexture_h

#include "Private/vtkMedVisGLResourceRegistry.h"

#include "vtkSmartPointer.h"
#include "vtkTextureObject.h" // for the getters
#include "vtkTimeStamp.h"

#include <functional>
#include <vector>

class vtkObject;
class vtkOpenGLRenderWindow;

class vtkMedVisLookupTexture : public vtkMedVisGLResource
{
public:
  /** What a table is built from. */
  struct Key
  {
    std::vector<vtkObject*> Sources; // identity, and MTime against the build time
    int Variant = 0;                 // e.g. the number of colour channels
    std::vector<double> Values;      // content compared exactly (e.g. clip planes)
  };

  /** The texels of one upload, computed by the stage that fills the table. */
  struct Texels
  {
    int Width = 0;
    int Height = 1; // 1 for a 1D table
    int Components = 1;
    std::vector<float> Values;
    const float* Data = nullptr; // texels held elsewhere; Values when nullptr
  };

  enum Result
  {
    Failed = -1,
    Unchanged = 0,
    Uploaded = 1
  };

  /**
   * `internalFormat` a GL float format (GL_R32F, GL_RGBA32F), `linear` the filter, `twoD` a 2D
   * texture (else 1D).
   */
  vtkMedVisLookupTexture(unsigned int internalFormat, bool linear, bool twoD);

  /** True when the texture is missing, invalidated, or `key` differs from its build key. */
  bool NeedsUpload(const Key& key) const;

  /**
   * Uploads width x height texels of `components` floats (height 1 for 1D) and records `key`;
   * false when OpenGL refuses (the texture is then invalid, the key forgotten).
   */
  bool Upload(vtkOpenGLRenderWindow* window, int width, int height, int components,
    const float* texels, Key key);

  /**
   * Uploads what `fill` computes when NeedsUpload(key) or `force`; `fill` runs only then.
   */
  Result Update(vtkOpenGLRenderWindow* window, Key key, const std::function<void(Texels&)>& fill,
    bool force = false);

  /** Marks the content stale while keeping the GL texture (it still counts as held). */
  void Invalidate();
  /** Uploaded, valid, and its GL texture alive. */
  bool IsValid() const;

  vtkTextureObject* GetTexture() const { return this->Texture; }

  /** The value range the table spans (set by the stage that fills it). */
  double Domain[2] = { 0.0, 1.0 };

  void ReleaseGraphicsResources(vtkWindow* window) override;
  vtkIdType GetGPUMemoryBytes() const override;
  int GetNumberOfGraphicsResources() const override;

private:
  unsigned int InternalFormat;
  bool Linear;
  bool TwoD;
  vtkSmartPointer<vtkTextureObject> Texture;
  Key BuiltKey;
  vtkTimeStamp BuildTime;
  bool Valid = false;
  vtkIdType Bytes = 0;
};

#endif
