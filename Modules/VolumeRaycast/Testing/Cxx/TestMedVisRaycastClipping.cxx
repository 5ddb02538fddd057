// Clip planes (issue 4), what images cannot show: moving a plane costs no shader build and no
// volume upload (only a plane-texture upload); the shader is specialised by mode, never by the
// number of planes; any number of planes renders without GL error; the clipping-mode API.
#include "MedVisTestHelpers.h"

#include "Private/vtkMedVisOpenGL.h"
#include "vtkMedVisHeadPhantomSource.h"
#include "vtkMedVisRaycastMapper.h"
#include "vtkPlane.h"
#include "vtkPlaneCollection.h"

#include <cmath>
#include <cstdio>

namespace
{
int& failures = medvistest::Failures();

// `count` planes tangent to a sphere of radius `r` about the origin, normals inward.
void SpherePlanes(vtkPlaneCollection* planes, int count, double r)
{
  planes->RemoveAllItems();
  const double golden = 3.14159265358979323846 * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < count; ++i)
  {
    const double z = 1.0 - (2.0 * i + 1.0) / count;
    const double rho = std::sqrt(std::max(0.0, 1.0 - z * z));
    const double u[3] = { rho * std::cos(golden * i), rho * std::sin(golden * i), z };
    vtkNew<vtkPlane> plane;
    plane->SetOrigin(r * u[0], r * u[1], r * u[2]);
    plane->SetNormal(-u[0], -u[1], -u[2]);
    planes->AddItem(plane);
  }
}

long long L(vtkIdType v)
{
  return static_cast<long long>(v);
}
}

int TestMedVisRaycastClipping(int, char*[])
{
  vtkNew<vtkMedVisHeadPhantomSource> head;
  head->SetDimensions(64, 64, 64);
  vtkNew<vtkMedVisRaycastMapper> mapper;
  mapper->SetInputConnection(head->GetOutputPort());
  vtkNew<vtkVolumeProperty> property;
  medvistest::MakeHeadProperty(property);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  vtkNew<vtkRenderer> renderer;
  renderer->AddVolume(volume);
  vtkNew<vtkRenderWindow> window;
  medvistest::SetUpWindow(window, 120, 120);
  window->AddRenderer(renderer);
  medvistest::FrameHead(renderer);
  vtkNew<medvistest::ErrorObserver> observer;
  observer->Watch(mapper);

  // ---- API --------------------------------------------------------------------------------------
  CHECK(mapper->GetClippingMode() == vtkMedVisRaycastMapper::CLIPPING_MODE_KEEP);
  mapper->SetClippingModeToCutAway();
  CHECK(mapper->GetClippingMode() == vtkMedVisRaycastMapper::CLIPPING_MODE_CUT_AWAY);
  mapper->SetClippingMode(7); // clamped
  CHECK(mapper->GetClippingMode() == vtkMedVisRaycastMapper::CLIPPING_MODE_CUT_AWAY);
  mapper->SetClippingModeToKeep();
  CHECK(mapper->GetClippingMode() == vtkMedVisRaycastMapper::CLIPPING_MODE_KEEP);

  window->Render();
  CHECK(mapper->GetLastRenderDrew());
  vtkSmartPointer<vtkImageData> unclipped = medvistest::Capture(window);
  CHECK(mapper->GetClippingPlaneUploadCount() == 0); // no planes, no plane texture

  // ---- 100 plane moves: one plane-texture upload each, no shader build, no volume upload
  // ---------
  vtkNew<vtkPlane> plane;
  plane->SetNormal(0.6, -0.5, 0.3);
  plane->SetOrigin(0.0, 0.0, 0.0);
  mapper->AddClippingPlane(plane);
  window->Render();
  CHECK(mapper->GetLastRenderDrew());
  const vtkIdType builds = mapper->GetShaderBuildCount();
  const vtkIdType uploads = mapper->GetVolumeUploadCount();
  const vtkIdType tables = mapper->GetTransferFunctionUploadCount();
  const vtkIdType planeUploads = mapper->GetClippingPlaneUploadCount();
  CHECK(builds == 2 && uploads == 1 && planeUploads == 1);
  CHECK(medvistest::MaxDifference(unclipped, medvistest::Capture(window)) > 0.1);
  for (int i = 0; i < 100; ++i)
  {
    plane->SetOrigin(-80.0 + 1.6 * i, 0.0, 0.0);
    plane->SetNormal(0.6, -0.5 + 0.01 * i, 0.3);
    window->Render();
    CHECK(mapper->GetLastRenderDrew());
  }
  // Unchanged planes: nothing uploaded at all.
  window->Render();
  window->Render();
  std::printf("after 100 plane moves: shader builds %lld (was %lld), volume uploads %lld (was "
              "%lld), tables %lld (was %lld), plane uploads %lld (was %lld)\n",
    L(mapper->GetShaderBuildCount()), L(builds), L(mapper->GetVolumeUploadCount()), L(uploads),
    L(mapper->GetTransferFunctionUploadCount()), L(tables),
    L(mapper->GetClippingPlaneUploadCount()), L(planeUploads));
  CHECK(mapper->GetShaderBuildCount() == builds);
  CHECK(mapper->GetVolumeUploadCount() == uploads);
  CHECK(mapper->GetTransferFunctionUploadCount() == tables);
  CHECK(mapper->GetClippingPlaneUploadCount() == planeUploads + 100);

  // ---- Moving the vtkVolume moves the planes' texture-space form: re-upload, no build ----------
  const vtkIdType beforeMove = mapper->GetClippingPlaneUploadCount();
  volume->SetPosition(3.0, 0.0, 0.0);
  window->Render();
  CHECK(mapper->GetClippingPlaneUploadCount() == beforeMove + 1);
  CHECK(mapper->GetShaderBuildCount() == builds);
  volume->SetPosition(0.0, 0.0, 0.0);

  // ---- Any number of planes: one shader per mode whatever the count, no GL error ----------------
  vtkNew<vtkPlaneCollection> planes;
  mapper->SetClippingPlanes(planes);
  for (int count : { 0, 1, 6, 8, 9, 64, 1024, 4096 })
  {
    SpherePlanes(planes, count, 70.0);
    for (int mode : { 0, 1 })
    {
      mapper->SetClippingMode(mode);
      window->Render();
      const GLenum error = glGetError();
      std::printf("%4d planes, %s: drew %d, planes used %d, GL error 0x%x, shader builds %lld\n",
        count, mode ? "cut-away" : "keep", mapper->GetLastRenderDrew() ? 1 : 0,
        mapper->GetLastClippingPlaneCount(), error, L(mapper->GetShaderBuildCount()));
      CHECK(mapper->GetLastRenderDrew());
      CHECK(mapper->GetLastClippingPlaneCount() == count);
      CHECK(error == GL_NO_ERROR);
      if (count == 0)
      {
        // No plane: exactly the unclipped picture, in either mode.
        CHECK(medvistest::MaxDifference(unclipped, medvistest::Capture(window)) == 0.0);
      }
    }
  }
  // Variants: no clipping, keep, cut-away; the count never added one.
  std::printf("shader builds in all: %lld\n", L(mapper->GetShaderBuildCount()));
  CHECK(mapper->GetShaderBuildCount() == 3);
  CHECK(mapper->GetVolumeUploadCount() == 1);

  // ---- Planes holding the whole box are dropped on the CPU, exactly ----------------------------
  // Keep: nothing is removed, the shader loops over no plane, the picture is the unclipped one.
  // Cut-away: the region holds the whole box, everything is removed.
  SpherePlanes(planes, 64, 1000.0);
  mapper->SetClippingModeToKeep();
  window->Render();
  std::printf("64 planes around the box, keep: planes in the shader %d\n",
    mapper->GetLastClippingPlaneCount());
  CHECK(mapper->GetLastClippingPlaneCount() == 0);
  CHECK(medvistest::MaxDifference(unclipped, medvistest::Capture(window)) == 0.0);
  mapper->SetClippingModeToCutAway();
  window->Render();
  double brightest = 0.0;
  {
    vtkSmartPointer<vtkImageData> shot = medvistest::Capture(window);
    vtkDataArray* px = shot->GetPointData()->GetScalars();
    for (vtkIdType i = 0; i < px->GetNumberOfValues(); ++i)
    {
      brightest = std::max(brightest, px->GetVariantValue(i).ToDouble());
    }
  }
  std::printf("64 planes around the box, cut-away: planes in the shader %d, brightest %g\n",
    mapper->GetLastClippingPlaneCount(), brightest);
  CHECK(brightest == 0.0);
  CHECK(glGetError() == GL_NO_ERROR);

  // ---- Keep one side, then the other: together they cover the unclipped footprint ---------------
  // (a composite picture does not add up, but every pixel the volume covers is covered by one.)
  planes->RemoveAllItems();
  mapper->SetClippingModeToKeep();
  vtkNew<vtkPlane> half;
  half->SetOrigin(0.0, 0.0, 0.0);
  half->SetNormal(1.0, 0.2, 0.0);
  planes->AddItem(half);
  window->Render();
  vtkSmartPointer<vtkImageData> keep = medvistest::Capture(window);
  mapper->SetClippingModeToCutAway(); // one plane: cut-away = the other half-space
  window->Render();
  vtkSmartPointer<vtkImageData> cut = medvistest::Capture(window);
  vtkDataArray* a = keep->GetPointData()->GetScalars();
  vtkDataArray* b = cut->GetPointData()->GetScalars();
  vtkDataArray* u = unclipped->GetPointData()->GetScalars();
  long long uncovered = 0, covered = 0;
  for (vtkIdType i = 0; i < u->GetNumberOfTuples(); ++i)
  {
    double su = 0, sa = 0, sb = 0;
    for (int c = 0; c < 3; ++c)
    {
      su += u->GetComponent(i, c);
      sa += a->GetComponent(i, c);
      sb += b->GetComponent(i, c);
    }
    // Faint edge pixels (a level or two) may round to 0 in both halves: not counted.
    if (su > 6)
    {
      ++covered;
      uncovered += (sa == 0 && sb == 0) ? 1 : 0;
    }
  }
  std::printf(
    "keep + cut-away of one plane: %lld of %lld covered pixels left dark\n", uncovered, covered);
  CHECK(covered > 1000 && uncovered == 0);

  CHECK(observer->Errors == 0 && observer->Warnings == 0);
  CHECK(glGetError() == GL_NO_ERROR);
  std::printf("%d failure(s)\n", failures);
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
