/**
 * @class   MedVisHistogram
 * @brief   Histogram of a volume's scalars, for the transfer-function editor.
 *
 * Counts the values of any scalar type into equal bins spanning the data range, in one pass
 * with vtkSMPTools (one partial histogram per thread, then summed). It is computed once per
 * loaded volume (about 0.1 s for the 70 M voxels of the whole-body CT), not per edit.
 */
#ifndef MedVisHistogram_h
#define MedVisHistogram_h

#include <cstdint>
#include <vector>

class vtkImageData;

class MedVisHistogram
{
public:
  /** Counts `image`'s point scalars into `bins` bins; false when there are none. */
  bool Compute(vtkImageData* image, int bins = 256);

  double GetMinimum() const { return this->Range[0]; }
  double GetMaximum() const { return this->Range[1]; }
  int GetNumberOfBins() const { return static_cast<int>(this->Counts.size()); }
  std::int64_t GetCount(int bin) const { return this->Counts[bin]; }
  std::int64_t GetLargestCount() const;

private:
  double Range[2] = { 0.0, 1.0 };
  std::vector<std::int64_t> Counts;
};

#endif
