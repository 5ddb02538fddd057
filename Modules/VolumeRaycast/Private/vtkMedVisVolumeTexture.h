/**
 * @class   vtkMedVisVolumeTexture
 * @brief   The scalars as a 3D texture: encoding, slab conversion, upload (private).
 *
 * What it does: chooses how a scalar type is stored on the GPU (native 8/16-bit codes, shifted
 * for signed types, float otherwise, with the exact way back to data values), uploads the
 * scalars when they, their dimensions or their encoding change (converting on the CPU slab by
 * slab where the type needs it, so the CPU copy never exceeds about 4 M voxels), and keeps the
 * interpolation as sampler state (no upload when it changes).
 *
 * What it does not: validate the input (vtkMedVisRenderRequest does), report errors (it returns
 * them), build the brick pyramid, or bind itself for drawing (vtkMedVisGLResourceRegistry does).
 *
 * Cost: one comparison of identity, MTime and dimensions per frame; an upload of the voxel bytes
 * in the texture's precision when the scalars change.
 */
#ifndef vtkMedVisVolumeTexture_h
#define vtkMedVisVolumeTexture_h

#include "Private/vtkMedVisGLResourceRegistry.h"

#include "vtkSmartPointer.h"
#include "vtkTextureObject.h" // for the getters
#include "vtkTimeStamp.h"
#include "vtkType.h"

#include <string>

class vtkDataArray;
class vtkOpenGLRenderWindow;

namespace medvis
{
// How the 3D texture stores the scalars, and the exact way back to data values:
// value = sample * Scale + Offset (sample as the shader reads it).
struct TextureEncoding
{
  int UploadType = VTK_VOID; // VTK type handed to OpenGL
  unsigned int InternalFormat = 0;
  double Scale = 1.0;
  double Offset = 0.0;
  int BytesPerVoxel = 0;
  bool Converted = false; // the CPU rewrites the values while uploading
  bool LossyConversion = false;
  bool IsFloat() const; // stored as 32-bit float (the only encoding that can hold NaN)
};

// The encoding of `scalarType`; false for an unsupported type.
bool ChooseEncoding(int scalarType, TextureEncoding& enc);

// The internal format, and the pixel format of an upload, of `components` (1-4) channels of the
// one-channel format `red` (every component in the scalar's native precision).
unsigned int ChannelsFormat(unsigned int red, int components);
unsigned int ChannelsPixelFormat(int components);

// Converts voxels [begin, end) of `array` (all components, interleaved) following `enc` into
// `out` ((end - begin) * components * enc.BytesPerVoxel bytes), for the encodings that rewrite
// values (enc.Converted).
void ConvertVoxels(vtkDataArray* array, const TextureEncoding& enc, vtkIdType begin, vtkIdType end,
  unsigned char* out);
}

class vtkMedVisVolumeTexture : public vtkMedVisGLResource
{
public:
  enum Result
  {
    Failed = -1,
    Unchanged = 0,
    Uploaded = 1
  };

  /** True when Update would upload (the scalars, dimensions or encoding changed). */
  bool NeedsUpload(
    vtkDataArray* scalars, const int dims[3], const medvis::TextureEncoding& encoding) const;

  /**
   * Uploads `scalars` (`dims` voxels, 1-4 components as 1-4 channels of the encoding's
   * precision) with `encoding` unless that very upload
   * is current; then sets the filter for `interpolation` (VTK_NEAREST/LINEAR_INTERPOLATION).
   * On failure `error` says why and the texture is gone.
   */
  Result Update(vtkOpenGLRenderWindow* window, vtkDataArray* scalars, const int dims[3],
    const medvis::TextureEncoding& encoding, int interpolation, std::string& error);

  vtkTextureObject* GetTexture() const { return this->Texture; }
  /** The encoding of the texture as uploaded. */
  const medvis::TextureEncoding& GetEncoding() const { return this->Encoding; }
  /** Bytes of the voxels in the texture (0 when none is uploaded). */
  vtkIdType GetBytes() const { return this->Bytes; }

  void ReleaseGraphicsResources(vtkWindow* window) override;
  vtkIdType GetGPUMemoryBytes() const override { return this->Bytes; }
  int GetNumberOfGraphicsResources() const override;

private:
  vtkSmartPointer<vtkTextureObject> Texture;
  medvis::TextureEncoding Encoding;
  vtkDataArray* Scalars = nullptr; // identity only, never dereferenced
  vtkTimeStamp BuildTime;          // when the scalars were uploaded
  int Dims[3] = { 0, 0, 0 };
  int Interpolation = -1;
  int Components = 1; // channels of the texture (the scalars' components)
  vtkIdType Bytes = 0;
};

#endif
