/**
 * @class   vtkMedVisParaViewHeadPhantomSource
 * @brief   The head phantom as ParaView's "MedVis Head Phantom" source, made piece by piece.
 *
 * What it does: vtkMedVisHeadPhantomSource, which already computes exactly the extent it is
 * asked for, and says so to the pipeline (CAN_PRODUCE_SUB_EXTENT): ParaView then gives every
 * rank its own extent. Without it the executive asks the source for the whole extent on one rank
 * and none on the others, and the "parallel" picture is one rank's.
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

protected:
  vtkMedVisParaViewHeadPhantomSource() = default;
  ~vtkMedVisParaViewHeadPhantomSource() override = default;

  int RequestInformation(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

private:
  vtkMedVisParaViewHeadPhantomSource(const vtkMedVisParaViewHeadPhantomSource&) = delete;
  void operator=(const vtkMedVisParaViewHeadPhantomSource&) = delete;
};

#endif
