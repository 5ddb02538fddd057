/**
 * @class   vtkMedVisParaViewHeadPhantomSource
 * @brief   The head phantom as ParaView's "MedVis Head Phantom" source, made piece by piece.
 *
 * What it does: vtkMedVisHeadPhantomSource, which already computes exactly the extent it is
 * asked for, and says so to the pipeline (CAN_PRODUCE_SUB_EXTENT): ParaView then gives every
 * rank its own extent. Without it the executive asks the source for the whole extent on one rank
 * and none on the others, and the "parallel" picture is one rank's.
 *
 * SplitAcrossRanks (default on) off: the old behaviour, the whole volume on rank 0 and nothing on
 * the others, kept for one purpose: a parallel reference image that goes through ParaView's
 * IceT compositing like the split one (pvbatch on one rank does not composite through IceT at
 * all), so that a comparison of the two measures our pieces and not ParaView's compositing path.
 *
 * What it does not: ghost cells (none are asked for by ParaView's volume representation).
 *
 * Cost: that of the phantom on each rank's extent.
 */
#ifndef vtkMedVisParaViewHeadPhantomSource_h
#define vtkMedVisParaViewHeadPhantomSource_h

#include "vtkMedVisHeadPhantomSource.h"
#include "vtkMedVisParaViewVolumeModule.h" // for the export macro

class VTKMEDVISPARAVIEWVOLUME_EXPORT vtkMedVisParaViewHeadPhantomSource
  : public vtkMedVisHeadPhantomSource
{
public:
  static vtkMedVisParaViewHeadPhantomSource* New();
  vtkTypeMacro(vtkMedVisParaViewHeadPhantomSource, vtkMedVisHeadPhantomSource);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Whether each rank makes its own piece (on, the default) or rank 0 the whole volume (off).
  vtkSetMacro(SplitAcrossRanks, vtkTypeBool);
  vtkGetMacro(SplitAcrossRanks, vtkTypeBool);
  vtkBooleanMacro(SplitAcrossRanks, vtkTypeBool);
  ///@}

protected:
  vtkMedVisParaViewHeadPhantomSource() = default;
  ~vtkMedVisParaViewHeadPhantomSource() override = default;

  int RequestInformation(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  vtkTypeBool SplitAcrossRanks = 1;

private:
  vtkMedVisParaViewHeadPhantomSource(const vtkMedVisParaViewHeadPhantomSource&) = delete;
  void operator=(const vtkMedVisParaViewHeadPhantomSource&) = delete;
};

#endif
