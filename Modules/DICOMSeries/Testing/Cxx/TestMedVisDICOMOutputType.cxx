// Unit tests of the DICOM reader's one choice of output scalar type
// (Private/vtkMedVisDICOMOutputType): the table of stored ranges x rescale -> VTK type, for the
// prediction from declared ranges and for decoded ranges, and the declared ranges themselves.
#include "MedVisDICOMStepTest.h"
#include "Private/vtkMedVisDICOMOutputType.h"

#include "vtkType.h"

#include <string>
#include <vector>

namespace
{
using namespace medvis::dicom;

const char* Name(int type)
{
  return type == VTK_SHORT       ? "short"
    : type == VTK_UNSIGNED_SHORT ? "unsigned short"
    : type == VTK_FLOAT          ? "float"
                                 : "other";
}
}

int TestMedVisDICOMOutputType(int, char*[])
{
  medvisdicom::StepChecker check;

  // Declared ranges.
  {
    const StoredRange u12 = DeclaredRange(12, false, 1, -1024);
    const StoredRange s12 = DeclaredRange(12, true, 1, 0);
    const StoredRange u16 = DeclaredRange(16, false, 1, 0);
    const StoredRange s8 = DeclaredRange(8, true, 2, 3);
    check(u12.Min == 0 && u12.Max == 4095 && u12.Slope == 1 && u12.Intercept == -1024,
      "DeclaredRange: unsigned 12 bits is [0, 4095]");
    check(s12.Min == -2048 && s12.Max == 2047, "DeclaredRange: signed 12 bits is [-2048, 2047]");
    check(u16.Min == 0 && u16.Max == 65535, "DeclaredRange: unsigned 16 bits is [0, 65535]");
    check(s8.Min == -128 && s8.Max == 127 && s8.Slope == 2 && s8.Intercept == 3,
      "DeclaredRange: signed 8 bits is [-128, 127], rescale kept");
  }

  // The table: one row per case, the expected type for declared and for decoded ranges.
  struct Row
  {
    const char* What;
    std::vector<StoredRange> Slices;
    int Declared, Decoded;
  };
  const std::vector<Row> table = {
    { "CT: unsigned 12 bit, intercept -1024", { { 0, 4095, 1, -1024 } }, VTK_SHORT, VTK_SHORT },
    { "signed 16 bit, no rescale", { { -32768, 32767, 1, 0 } }, VTK_SHORT, VTK_SHORT },
    { "unsigned 16 bit, no rescale", { { 0, 65535, 1, 0 } }, VTK_UNSIGNED_SHORT,
      VTK_UNSIGNED_SHORT },
    { "unsigned 16 bit, low values only", { { 0, 30000, 1, 0 } }, VTK_SHORT, VTK_SHORT },
    // The one case where the two sources differ: an integer range wider than both 16-bit types.
    { "signed 16 bit plus intercept -1024", { { -32768, 32767, 1, -1024 } }, VTK_SHORT, VTK_FLOAT },
    { "unsigned 16 bit, slope 2", { { 0, 65535, 2, 0 } }, VTK_SHORT, VTK_FLOAT },
    { "fractional slope", { { 0, 100, 0.5, 0 } }, VTK_FLOAT, VTK_FLOAT },
    { "fractional intercept", { { 0, 100, 1, 0.5 } }, VTK_FLOAT, VTK_FLOAT },
    { "slope within 1e-6 of an integer", { { 0, 100, 1.0000001, 0 } }, VTK_SHORT, VTK_SHORT },
    { "negative slope swaps the ends", { { 0, 100, -1, 0 } }, VTK_SHORT, VTK_SHORT },
    { "negative slope above 32767", { { 0, 40000, -1, 40000 } }, VTK_UNSIGNED_SHORT,
      VTK_UNSIGNED_SHORT },
    { "slices whose union needs unsigned", { { 0, 30000, 1, 0 }, { 0, 30000, 1, 30000 } },
      VTK_UNSIGNED_SHORT, VTK_UNSIGNED_SHORT },
    { "one fractional slice makes it float", { { 0, 10, 1, 0 }, { 0, 10, 0.25, 0 } }, VTK_FLOAT,
      VTK_FLOAT },
    { "negative values of one slice rule out unsigned", { { 0, 60000, 1, 0 }, { 0, 10, 1, -5 } },
      VTK_SHORT, VTK_FLOAT },
    { "no slices", {}, VTK_SHORT, VTK_SHORT },
  };
  int rows = 0;
  for (const Row& row : table)
  {
    const int declared = ChooseScalarType(row.Slices, RangeSource::Declared);
    const int decoded = ChooseScalarType(row.Slices, RangeSource::Decoded);
    check(declared == row.Declared,
      std::string(row.What) + ": declared -> " + Name(declared) + ", expected " +
        Name(row.Declared));
    check(decoded == row.Decoded,
      std::string(row.What) + ": decoded -> " + Name(decoded) + ", expected " + Name(row.Decoded));
    ++rows;
  }
  check(rows == 15, "all 15 rows of the table ran");
  return check.Done("TestMedVisDICOMOutputType", 35);
}
