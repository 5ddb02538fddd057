#include "Private/vtkMedVisFrameTimer.h"

#include "Private/vtkMedVisOpenGL.h"

#include <algorithm>
#include <cmath>

//------------------------------------------------------------------------------
double vtkMedVisFrameTimer::UpdateFactor(double allocated, double lastDrawTime, double maxFactor)
{
  // Frame time scales about as 1/step, so the factor follows the ratio of the measured GPU time
  // to the time the renderer allocated to this volume (damped by a square root, since the
  // measurement lags a frame). Still renders use the full quality.
  //
  // The GPU time alone can miss the work: Mesa's llvmpipe rasterises after the query has ended
  // (a fraction of a millisecond for frames of well over 100 ms). So between consecutive
  // interactive frames less than a second apart, the wall-clock period from one frame's start to
  // the next stands in when it is longer: what an interacting user waits for. (It also counts the
  // rest of the scene, so a volume beside heavy geometry coarsens more than its own cost asks;
  // VTK's mappers measure wall-clock time as well.)
  const auto now = std::chrono::steady_clock::now();
  const double period =
    this->HaveLastStart ? std::chrono::duration<double>(now - this->LastStart).count() : 0.0;
  this->LastStart = now;
  this->HaveLastStart = true;
  const bool interactive = allocated > 0.0 && allocated < 1.0;
  if (!interactive)
  {
    this->Factor = 1.0;
    this->WasInteractive = false;
    return 1.0;
  }
  double measured = lastDrawTime;
  if (this->WasInteractive && period < 1.0)
  {
    measured = std::max(measured, period);
  }
  this->WasInteractive = true;
  if (measured > 0.0)
  {
    this->Factor =
      std::min(maxFactor, std::max(1.0, this->Factor * std::sqrt(measured / allocated)));
  }
  return this->Factor;
}

//------------------------------------------------------------------------------
vtkMedVisFrameTimer::Levels vtkMedVisFrameTimer::Share(
  double reduction, double maxStep, double minImage, double maxImage)
{
  // The step first, up to StepFirst; the image distance takes the rest, on the rung nearest (in
  // ratio) to the distance the rest asks for; the step then makes up the difference either way
  // (down to 1 where the rung saves more than asked, up to maxStep where the image distance is
  // at its maximum).
  Levels levels;
  const double r = std::max(1.0, reduction);
  const double steps = std::max(1.0, maxStep);
  const double first = std::min({ r, steps, StepFirst });
  const double wanted = std::sqrt(r / first);
  double image = 1.0;
  for (double rung : { 1.5, 2.0, 3.0, 4.0, 6.0, 8.0, 12.0, 16.0, 24.0, 32.0, 48.0, 64.0, 96.0 })
  {
    if (rung > maxImage || std::sqrt(image * rung) > wanted)
    {
      break;
    }
    image = rung;
  }
  image = std::min(std::max(image, minImage), maxImage);
  levels.ImageDistance = image;
  levels.StepFactor = std::min(steps, std::max(1.0, r / std::max(1.0, image * image)));
  return levels;
}

//------------------------------------------------------------------------------
void vtkMedVisFrameTimer::Begin(double& lastDrawTime)
{
  // The previous frame's query is read once its result is there (no stall); a new one is
  // started only when none is pending.
  const bool timers = MEDVIS_GL_HAS_VERSION_3_3 || MEDVIS_GL_HAS_ARB_timer_query;
  if (timers && this->Query && this->Pending)
  {
    GLint available = 0;
    glGetQueryObjectiv(this->Query, GL_QUERY_RESULT_AVAILABLE, &available);
    if (available)
    {
      GLuint64 nanoseconds = 0;
      glGetQueryObjectui64v(this->Query, GL_QUERY_RESULT, &nanoseconds);
      lastDrawTime = static_cast<double>(nanoseconds) * 1e-9;
      this->Pending = false;
    }
  }
  if (timers && !this->Query)
  {
    glGenQueries(1, &this->Query);
  }
  this->Timing = timers && this->Query && !this->Pending;
  if (this->Timing)
  {
    glBeginQuery(GL_TIME_ELAPSED, this->Query);
  }
}

void vtkMedVisFrameTimer::End()
{
  if (this->Timing)
  {
    glEndQuery(GL_TIME_ELAPSED);
    this->Pending = true;
    this->Timing = false;
  }
}

//------------------------------------------------------------------------------
void vtkMedVisFrameTimer::ReleaseGraphicsResources(vtkWindow*)
{
  if (this->Query)
  {
    // The guard calls this with the owning context current.
    glDeleteQueries(1, &this->Query);
    this->Query = 0;
  }
  this->Pending = false;
  this->Timing = false;
}
