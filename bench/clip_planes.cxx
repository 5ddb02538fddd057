// Benchmark (not a test): frame time of vtkMedVisRaycastMapper with 0/8/64/1024 clip planes.
//   clip_planes <phantom size> <width> <frames> <planes...>
// Renders the head phantom (composite, CT property) in an off-screen window of width x width,
// the camera turning 2 degrees per frame; each frame is Render() + WaitForCompletion() (a
// glFinish). One warm-up frame per configuration (shader build, texture uploads) is not timed.
// Five plane sets per count (keep mode unless said):
//   enclosing - tangent to a sphere around the whole data box: the mapper finds on the CPU that
//               they change nothing and drops them (the shader loops over none);
//   grazing   - tangent to a sphere of 0.98 x the box's half-size: every plane crosses the box,
//               so the shader loops over all of them, but they only cut air from the corners and
//               near the faces (the head lies inside): the closest to the bare cost of the loop;
//   corner    - through a point 2 voxels inside one corner, normals near the box diagonal:
//               every plane cuts a small tip of air off that corner and is looped over by every
//               ray: the bare cost of the per-ray plane loop in keep mode;
//   tiny      - cut-away mode, tangent to a sphere of 2 voxels about the centre: every plane
//               crosses the box and every ray loops over all of them, but almost no sample is
//               removed: the bare cost of the per-ray plane loop;
//   cutting   - tangent to a sphere of 0.6 x the half-size: the realistic case, where clipping
//               also shortens the rays.
// Output, one CSV line per configuration:
//   phantom,width,planes,set,frames,median_ms,min_ms,planes_in_shader
#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkImageData.h"
#include "vtkMedVisHeadPhantomSource.h"
#include "vtkMedVisRaycastMapper.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlane.h"
#include "vtkPlaneCollection.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace
{
// `count` planes through a point `inset` inside the box's lower corner, normals spread within
// 25 degrees of the box diagonal: each cuts a small tip of air off that corner, none holds the
// whole box, so the shader loops over all of them while removing almost nothing.
void CornerPlanes(vtkPlaneCollection* planes, int count, const double bounds[6], double inset)
{
  planes->RemoveAllItems();
  const double golden = 3.14159265358979323846 * (3.0 - std::sqrt(5.0));
  const double d = 1.0 / std::sqrt(3.0);
  // Two unit vectors orthogonal to the diagonal (1,1,1)/sqrt(3).
  const double e1[3] = { 1.0 / std::sqrt(2.0), -1.0 / std::sqrt(2.0), 0.0 };
  const double e2[3] = { 1.0 / std::sqrt(6.0), 1.0 / std::sqrt(6.0), -2.0 / std::sqrt(6.0) };
  const double spread = std::tan(25.0 * 3.14159265358979323846 / 180.0);
  for (int i = 0; i < count; ++i)
  {
    const double r = spread * std::sqrt((i + 0.5) / count);
    const double a = golden * i;
    double n[3];
    for (int k = 0; k < 3; ++k)
    {
      n[k] = d + r * (std::cos(a) * e1[k] + std::sin(a) * e2[k]);
    }
    vtkNew<vtkPlane> plane;
    plane->SetOrigin(bounds[0] + inset, bounds[2] + inset, bounds[4] + inset);
    plane->SetNormal(n);
    planes->AddItem(plane);
  }
}

void SpherePlanes(vtkPlaneCollection* planes, int count, double radius)
{
  planes->RemoveAllItems();
  const double golden = 3.14159265358979323846 * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < count; ++i)
  {
    const double z = 1.0 - (2.0 * i + 1.0) / count;
    const double rho = std::sqrt(std::max(0.0, 1.0 - z * z));
    const double u[3] = { rho * std::cos(golden * i), rho * std::sin(golden * i), z };
    vtkNew<vtkPlane> plane;
    plane->SetOrigin(radius * u[0], radius * u[1], radius * u[2]);
    plane->SetNormal(-u[0], -u[1], -u[2]);
    planes->AddItem(plane);
  }
}

// The CT property the tests use too.
void HeadProperty(vtkVolumeProperty* property)
{
  vtkMedVisHeadPhantomSource::ApplyCTProperty(property);
}
}

int main(int argc, char* argv[])
{
  if (argc < 5)
  {
    std::fprintf(stderr, "usage: clip_planes <phantom size> <width> <frames> <planes...>\n");
    return EXIT_FAILURE;
  }
  const int n = std::atoi(argv[1]);
  const int width = std::atoi(argv[2]);
  const int frames = std::max(1, std::atoi(argv[3]));

  vtkNew<vtkMedVisHeadPhantomSource> head;
  head->SetDimensions(n, n, n);
  head->Update();
  double bounds[6];
  head->GetOutput()->GetBounds(bounds);
  double halfDiagonal = 0.0, halfSize = 0.0;
  for (int a = 0; a < 3; ++a)
  {
    const double h = 0.5 * (bounds[2 * a + 1] - bounds[2 * a]);
    halfDiagonal += h * h;
    halfSize = std::max(halfSize, h);
  }
  halfDiagonal = std::sqrt(halfDiagonal);

  vtkNew<vtkMedVisRaycastMapper> mapper;
  mapper->SetInputData(head->GetOutput());
  vtkNew<vtkPlaneCollection> planes;
  mapper->SetClippingPlanes(planes);
  vtkNew<vtkVolumeProperty> property;
  HeadProperty(property);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  vtkNew<vtkRenderer> renderer;
  renderer->AddVolume(volume);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(width, width);
  window->AddRenderer(renderer);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetPosition(0.0, -1.0, 0.0);
  camera->SetViewUp(0.0, 0.0, 1.0);
  camera->Elevation(20.0);
  renderer->ResetCamera();
  camera->Zoom(1.5);

  std::printf("phantom,width,planes,set,frames,median_ms,min_ms,planes_in_shader\n");
  for (int k = 4; k < argc; ++k)
  {
    const int count = std::atoi(argv[k]);
    for (const char* set : { "enclosing", "grazing", "corner", "tiny", "cutting" })
    {
      const std::string name = set;
      if (count == 0 && name != "enclosing")
      {
        continue; // 0 planes is one configuration
      }
      // Enclosing: a sphere wider than the box's half-diagonal, so the whole box lies on every
      // plane's kept side whatever the count.
      const double voxel = 2.0 * halfSize / (n - 1);
      const double radius = name == "enclosing" ? 1.5 * halfDiagonal
        : name == "grazing"                     ? 0.98 * halfSize
        : name == "tiny"                        ? 2.0 * voxel
                                                : 0.6 * halfSize;
      if (name == "corner")
      {
        CornerPlanes(planes, count, bounds, 2.0 * voxel);
      }
      else
      {
        SpherePlanes(planes, count, radius);
      }
      mapper->SetClippingMode(name == "tiny" ? vtkMedVisRaycastMapper::CLIPPING_MODE_CUT_AWAY
                                             : vtkMedVisRaycastMapper::CLIPPING_MODE_KEEP);
      window->Render(); // warm-up: shader variant, plane texture
      if (k == 4 && name == "enclosing")
      {
        // Which OpenGL implementation the numbers belong to, for the report (on stderr).
        const std::string caps = window->ReportCapabilities();
        const size_t at = caps.find("OpenGL renderer string:");
        if (at != std::string::npos)
        {
          std::fprintf(
            stderr, "renderer: %s\n", caps.substr(at + 24, caps.find('\n', at) - at - 24).c_str());
        }
      }
      window->WaitForCompletion(); // glFinish: the frame is really done
      std::vector<double> times;
      for (int f = 0; f < frames; ++f)
      {
        camera->Azimuth(2.0);
        const auto t0 = std::chrono::steady_clock::now();
        window->Render();
        window->WaitForCompletion(); // glFinish: the frame is really done
        times.push_back(
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
      }
      camera->Azimuth(-2.0 * frames); // every configuration sees the same views
      std::vector<double> sorted = times;
      std::sort(sorted.begin(), sorted.end());
      std::printf("%d,%d,%d,%s,%d,%.1f,%.1f,%d\n", n, width, count, count ? set : "none", frames,
        sorted[sorted.size() / 2], sorted.front(), mapper->GetLastClippingPlaneCount());
      std::fflush(stdout);
    }
  }
  if (!mapper->GetLastRenderDrew())
  {
    std::fprintf(stderr, "the mapper did not draw\n");
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
