/**
 * @class   vtkMedVisFrameTimer
 * @brief   GPU time of the ray-casting pass and the interactive level of detail it steers
 *          (private).
 *
 * What it does: wraps the draw in one GL_TIME_ELAPSED query, read back a frame later once its
 * result is available (never stalls; a new query starts only when none is pending), and turns
 * the measured time and the vtkVolume's allocated render time into the sample-distance factor
 * of interactive frames (damped by a square root, capped by the mapper's maximum; still frames
 * use 1). Where the wall-clock period between consecutive interactive frames is longer than the
 * GPU time, the period counts: some renderers' timer queries miss the work (llvmpipe).
 *
 * What it does not: choose the base sample distance (vtkMedVisRenderRequest does) or draw.
 *
 * Cost: one query object; per frame at most one availability check, one result read and one
 * query begin/end.
 */
#ifndef vtkMedVisFrameTimer_h
#define vtkMedVisFrameTimer_h

#include "Private/vtkMedVisGLResourceRegistry.h"

#include <chrono>

class vtkMedVisFrameTimer : public vtkMedVisGLResource
{
public:
  /**
   * The sample-distance factor of this frame for `allocated` seconds of render time (interactive
   * when in (0, 1)), `lastDrawTime` the last measured pass (<= 0: none yet) and `maxFactor`.
   */
  double UpdateFactor(double allocated, double lastDrawTime, double maxFactor);

  /** The two levers of an interactive frame (vtkMedVisRaycastMapper's level of detail). */
  struct Levels
  {
    double StepFactor = 1.0;    // the sample distance along the rays grows by this
    double ImageDistance = 1.0; // pixels between rays (the image sample distance)
  };
  /**
   * Shares out a work reduction `reduction` (the UpdateFactor of an interactive frame, work
   * taken as inversely proportional to StepFactor * ImageDistance^2) between the two levers:
   * the step first, up to StepFirst; the rest goes to the image distance, on the rung of the
   * ladder 1, 1.5, 2, 3, 4, 6, 8, ... nearest to it (few target sizes: the offscreen target is
   * not reallocated every frame) within [minImage, maxImage]; the step then makes up the
   * difference, down to 1 or up to maxStep. Why in that order: at equal work the step of twice
   * the still step costs the least error, beyond it a coarser grid costs less than a longer
   * step (measured on the head phantom, vtkMedVisRaycastMapper's class doc).
   */
  static Levels Share(double reduction, double maxStep, double minImage, double maxImage);
  static constexpr double StepFirst = 2.0;
  /** Whether the last UpdateFactor was for an interactive frame. */
  bool IsInteractive() const { return this->WasInteractive; }

  /**
   * Reads the pending result into `lastDrawTime` when it is there, and starts a query for this
   * pass when none is pending (GL 3.3 or ARB_timer_query).
   */
  void Begin(double& lastDrawTime);
  /** Ends the query Begin started, if any. */
  void End();

  void ReleaseGraphicsResources(vtkWindow* window) override;
  vtkIdType GetGPUMemoryBytes() const override { return 0; }
  int GetNumberOfGraphicsResources() const override { return this->Query ? 1 : 0; }

private:
  unsigned int Query = 0;
  bool Pending = false;
  bool Timing = false;
  double Factor = 1.0;
  std::chrono::steady_clock::time_point LastStart; // of the previous frame's UpdateFactor
  bool HaveLastStart = false;
  bool WasInteractive = false; // the previous frame was interactive
};

#endif
