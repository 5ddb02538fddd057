// The reference raycaster against exact answers (constant box opacity, ramp MIP/MinIP, average
// and additive closed forms) and against itself at half the step (convergence), so that the
// ground truth the stress suite relies on is itself checked.
#include "MedVisTestHelpers.h"

#include "vtkMedVisAnalyticPhantomSource.h"
#include "vtkMedVisHeadPhantomSource.h"
#include "vtkMedVisImageMetrics.h"
#include "vtkMedVisRaycastMapper.h"
#include "vtkMedVisReferenceRaycaster.h"

#include <cstdio>

namespace
{
int failures = 0;
void CheckNear(const char* what, double got, double expected, double tol)
{
  const bool ok = std::abs(got - expected) <= tol;
  std::printf("%-52s got %.7f expected %.7f %s\n", what, got, expected, ok ? "ok" : "FAIL");
  if (!ok)
  {
    std::cerr << "ERROR: " << what << ": got " << got << ", expected " << expected << "\n";
    ++failures;
  }
}

double CentreRed(vtkImageData* image)
{
  int dims[3];
  image->GetDimensions(dims);
  return image->GetScalarComponentAsDouble(dims[0] / 2, dims[1] / 2, 0, 0);
}
}

int TestMedVisReferenceRaycaster(int, char*[])
{
  vtkNew<vtkRenderer> renderer; // only its camera and viewport are used: no window needed
  vtkNew<vtkMedVisRaycastMapper> mapper;
  vtkNew<vtkVolumeProperty> property;
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  renderer->AddVolume(volume); // for ResetCamera
  vtkNew<vtkMedVisReferenceRaycaster> reference;
  reference->SetRenderer(renderer);
  reference->SetVolume(volume);
  reference->SetSize(41, 41);
  vtkCamera* camera = renderer->GetActiveCamera();

  // ---- Constant box of thickness 31: 1-(1-a)^(L/u) --------------------------------------------
  vtkNew<vtkMedVisAnalyticPhantomSource> box;
  box->SetPhantomToConstantBox();
  box->SetDimensions(32, 32, 32);
  box->SetPhysicalSize(31, 31, 31);
  box->SetCenter(15.5, 15.5, 15.5);
  mapper->SetInputConnection(box->GetOutputPort());
  medvistest::MakeGreyProperty(property, 0.0, 1.0, 0.1);
  property->GetRGBTransferFunction()->RemoveAllPoints();
  property->GetRGBTransferFunction()->AddRGBPoint(0, 1, 1, 1);
  property->GetRGBTransferFunction()->AddRGBPoint(1, 1, 1, 1);
  property->SetScalarOpacityUnitDistance(4.0);
  camera->SetFocalPoint(15.5, 15.5, 15.5);
  camera->SetPosition(15.5, 15.5, 215.5);
  camera->SetViewUp(0, 1, 0);
  camera->SetClippingRange(100, 300);
  for (bool parallel : { true, false })
  {
    camera->SetParallelProjection(parallel);
    camera->SetParallelScale(30);
    reference->Render();
    CheckNear(parallel ? "box opacity, parallel" : "box opacity, perspective",
      CentreRed(reference->GetOutput()), 1.0 - std::pow(0.9, 31.0 / 4.0), 1e-6);
  }
  // ---- PixelStride: the lattice's pixels exactly as traced alone, the others black -------------
  {
    reference->Render(); // perspective: every pixel of the box differs from its neighbours
    vtkNew<vtkImageData> whole;
    whole->DeepCopy(reference->GetOutput());
    reference->SetPixelStride(4);
    reference->Render();
    reference->SetPixelStride(1);
    vtkDataArray* traced = reference->GetTracedPixels()->GetPointData()->GetScalars();
    vtkDataArray* sparse = reference->GetOutput()->GetPointData()->GetScalars();
    vtkDataArray* full = whole->GetPointData()->GetScalars();
    int tracedCount = 0, wrong = 0;
    for (int y = 0; y < 41; ++y)
    {
      for (int x = 0; x < 41; ++x)
      {
        const vtkIdType p = y * 41 + x;
        const bool onLattice = x % 4 == 0 || y % 4 == 0;
        tracedCount += traced->GetComponent(p, 0) != 0 ? 1 : 0;
        wrong += (traced->GetComponent(p, 0) != 0) != onLattice ? 1 : 0;
        for (int c = 0; c < 4; ++c)
        {
          wrong += sparse->GetComponent(p, c) != (onLattice ? full->GetComponent(p, c) : 0.0);
        }
      }
    }
    // Rows 0, 4, ..., 40 (11) in full, and columns 0, 4, ..., 40 in the other 30 rows.
    CheckNear("pixel stride 4: traced pixels", tracedCount, 11 * 41 + 30 * 11, 0.0);
    CheckNear("pixel stride 4: pixels unlike the whole picture's or the lattice", wrong, 0, 0.0);
    reference->Render();
    CheckNear("pixel stride back to 1: traced pixels",
      reference->GetTracedPixels()->GetPointData()->GetScalars()->GetRange()[0], 1.0, 0.0);
  }
  camera->ParallelProjectionOn();
  mapper->SetBlendModeToAverageIntensity();
  medvistest::MakeGreyProperty(property, -1.0, 3.0, 0.6);
  reference->Render();
  CheckNear("average of a constant", CentreRed(reference->GetOutput()), 0.3, 1e-6);
  mapper->SetBlendModeToAdditive();
  property->SetScalarOpacityUnitDistance(62.0);
  reference->Render();
  CheckNear("additive of a constant", CentreRed(reference->GetOutput()), 0.6 * 0.5 * 0.5, 1e-6);

  // ---- Ramp along x: MIP at the entry, MinIP at the exit, through a window -----------------
  vtkNew<vtkMedVisAnalyticPhantomSource> ramp;
  ramp->SetPhantomToLinearRamp();
  ramp->SetDimensions(32, 8, 8);
  ramp->SetPhysicalSize(31, 7, 7);
  ramp->SetCenter(15.5, 3.5, 3.5);
  ramp->SetRampOffset(0.0);
  ramp->SetRampSlope(1.0);
  mapper->SetInputConnection(ramp->GetOutputPort());
  medvistest::MakeGreyProperty(property, 0.0, 1.0, 1.0);
  mapper->SetWindow(-10, 40);
  camera->SetFocalPoint(15.5, 3.5, 3.5);
  camera->SetPosition(215.5, 3.5, 3.5);
  camera->SetParallelScale(20);
  mapper->SetBlendModeToMaximumIntensity();
  reference->Render();
  CheckNear("ramp MIP (value 31 at the entry)", CentreRed(reference->GetOutput()), 0.82, 1e-6);
  mapper->SetBlendModeToMinimumIntensity();
  reference->Render();
  CheckNear("ramp MinIP (value 0 at the exit)", CentreRed(reference->GetOutput()), 0.2, 1e-6);
  mapper->ResetWindow();

  // ---- Convergence: halving the step changes nothing visible ---------------------------------
  vtkNew<vtkMedVisHeadPhantomSource> head;
  head->SetDimensions(64, 64, 64);
  mapper->SetInputConnection(head->GetOutputPort());
  mapper->SetBlendModeToComposite();
  medvistest::MakeHeadProperty(property);
  reference->SetSize(96, 96);
  medvistest::FrameHead(renderer);
  camera->ParallelProjectionOff();
  renderer->ResetCamera();
  vtkNew<vtkMedVisAnalyticPhantomSource> ml;
  ml->SetPhantomToMarschnerLobb();
  for (int scene = 0; scene < 2; ++scene)
  {
    if (scene == 1)
    {
      ml->SetPhysicalSize(80, 80, 80);
      mapper->SetInputConnection(ml->GetOutputPort());
      medvistest::MakeGreyProperty(property, 0.0, 1.0, 0.1);
      renderer->ResetCamera();
    }
    reference->SetStepsPerVoxel(16);
    reference->Render();
    vtkNew<vtkImageData> coarse;
    coarse->DeepCopy(reference->GetOutput());
    reference->SetStepsPerVoxel(32);
    reference->Render();
    vtkNew<vtkMedVisImageMetrics> metrics;
    metrics->Compare(coarse, reference->GetOutput());
    std::printf("%s: 16 vs 32 steps per voxel: max %.6f, rmse %.6f (%.2f s at 32)\n",
      scene ? "Marschner-Lobb composite" : "head composite", metrics->GetMaximumError(),
      metrics->GetRMSE(), reference->GetRenderTime());
    CheckNear(scene ? "Marschner-Lobb: converged (max change)" : "head: converged (max change)",
      metrics->GetMaximumError(), 0.0, 1e-3);
    if (metrics->GetNumberOfFootprintPixels() < 1000)
    {
      std::cerr << "ERROR: the convergence scene is nearly empty\n";
      ++failures;
    }
  }
  std::printf("%d failure(s)\n", failures);
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
