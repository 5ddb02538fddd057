/**
 * @brief   The one choice of the DICOM reader's output scalar type.
 *
 * What it does: given, per slice, a range of normalised stored values and the rescale slope and
 * intercept, returns the narrowest type that holds every rescaled value exactly: VTK_SHORT when
 * all values are integers in [-32768, 32767], VTK_UNSIGNED_SHORT for integers in [0, 65535],
 * VTK_FLOAT otherwise. The same rule serves the prediction from the headers
 * (RequestInformation: the range BitsStored allows) and the settled type (RequestData: the
 * range the decoded values span); they differ in one case only: an integer range that fits
 * neither 16-bit type is predicted VTK_SHORT from declared ranges (signed 16 bit plus an
 * intercept: real CT values fit int16) and becomes VTK_FLOAT once decoded values say so.
 *
 * What it does not: look at voxels (the caller gives the ranges) or convert anything.
 *
 * Cost: one pass over the slices.
 */
#ifndef vtkMedVisDICOMOutputType_h
#define vtkMedVisDICOMOutputType_h

#include <vector>

namespace medvis
{
namespace dicom
{
struct StoredRange
{
  double Min = 0.0, Max = 0.0; // normalised stored values
  double Slope = 1.0, Intercept = 0.0;
};

enum class RangeSource
{
  Declared, // what the headers allow (BitsStored, PixelRepresentation)
  Decoded   // what the decoded values span
};

/** VTK_SHORT, VTK_UNSIGNED_SHORT or VTK_FLOAT for these slices. */
int ChooseScalarType(const std::vector<StoredRange>& slices, RangeSource source);

/** The stored range BitsStored and PixelRepresentation allow: [-2^(b-1), 2^(b-1)-1] or [0, 2^b-1].
 */
StoredRange DeclaredRange(int bitsStored, bool isSigned, double slope, double intercept);
}
}

#endif
