// Baseline-image scenes of the surface modes on the real whole-body CT (../shared/data, -D), one
// per ctest entry (-scene <name>): skin and bone isosurfaces, a shaded bone composite, a DRR and a
// 2D transfer function isolating the soft-tissue/bone boundary, chosen from the value x |gradient|
// histogram (vtkMedVisGradientHistogram). Seen from the front (anterior, -y in LPS), head up (+z),
// the patient table cut off by a plane behind the back (y = -45 mm, as scripts/preset-gallery.sh).
// Compared with Testing/Baseline/TestMedVisCT<Name>.png; exit 125 (skipped) without the data.
#include "MedVisTestHelpers.h"
#include "MedVisTransferFunction2D.h"

#include "vtkColorTransferFunction.h"
#include "vtkContourValues.h"
#include "vtkFloatArray.h"
#include "vtkMedVisDICOMSeriesReader.h"
#include "vtkMedVisGradientHistogram.h"
#include "vtkMedVisRaycastMapper.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlane.h"
#include "vtkPointData.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <vector>

namespace
{
double Seconds(std::chrono::steady_clock::time_point since)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

void ShadeSurface(vtkVolumeProperty* property)
{
  property->ShadeOn();
  property->SetAmbient(0.25);
  property->SetDiffuse(0.75);
  property->SetSpecular(0.25);
  property->SetSpecularPower(20.0);
}

// One opaque isosurface in a constant colour.
void MakeIsoSurface(vtkVolumeProperty* property, vtkMedVisRaycastMapper* mapper, double value,
  double r, double g, double b)
{
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(-1024.0, r, g, b);
  color->AddRGBPoint(3071.0, r, g, b);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(-1024.0, 1.0);
  opacity->AddPoint(3071.0, 1.0);
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetInterpolationTypeToLinear();
  ShadeSurface(property);
  property->GetIsoSurfaceValues()->SetValue(0, value);
  mapper->SetBlendModeToIsoSurface();
}

// The soft-tissue/bone boundary read off the value x |g| histogram, on the 2D table's own axes
// (value window [lo, hi], |g| over 0 .. top): the soft-tissue peak is the most frequent value
// in [-200, 200] HU; its |g| spread (90th percentile) is the noise of a homogeneous tissue. The
// boundary's partial-volume voxels lie between soft tissue and cortical bone in value and well
// above that noise in |g|; cancellous bone, contrast-filled vessels and the bones' insides have
// such values at low |g| and are left out.
struct BoundaryRegion
{
  double SoftTissue = 0.0;
  double NoiseGradient = 0.0;
  double V0 = 0.0, V1 = 0.0, G0 = 0.0;
  double SelectedFraction = 0.0;
};

bool ChooseBoneBoundary(vtkImageData* ct, double lo, double hi, double top, BoundaryRegion& region)
{
  vtkNew<vtkMedVisGradientHistogram> histogram;
  histogram->SetInputData(ct);
  const int nv = 150; // 20 HU bins over [-1000, 2000]
  const int ng = 64;
  histogram->SetValueBins(nv);
  histogram->SetGradientBins(ng);
  histogram->SetValueRange(lo, hi);
  histogram->SetGradientMagnitudeRange(0.0, top);
  const auto start = std::chrono::steady_clock::now();
  histogram->Update();
  std::printf("gradient histogram %dx%d of %lld voxels: %.2f s\n", nv, ng,
    static_cast<long long>(histogram->GetLastCountedVoxels()), Seconds(start));
  vtkDataArray* logCount = histogram->GetOutput()->GetPointData()->GetScalars();
  if (!logCount || logCount->GetNumberOfTuples() != nv * ng)
  {
    std::cerr << "ERROR: the gradient histogram has no " << nv << "x" << ng << " scalars\n";
    return false;
  }
  auto count = [&](int i, int j) { return std::expm1(logCount->GetComponent(i + nv * j, 0)); };
  const double bw = (hi - lo) / nv, bh = top / ng;
  auto valueOf = [&](int i) { return lo + (i + 0.5) * bw; };

  // Soft-tissue peak among the low-gradient voxels (the lowest quarter of the |g| axis).
  int peak = -1;
  double best = -1.0;
  for (int i = 0; i < nv; ++i)
  {
    if (valueOf(i) < -200.0 || valueOf(i) > 200.0)
    {
      continue;
    }
    double c = 0.0;
    for (int j = 0; j < ng / 4; ++j)
    {
      c += count(i, j);
    }
    if (c > best)
    {
      best = c;
      peak = i;
    }
  }
  if (peak < 0 || best <= 0.0)
  {
    std::cerr << "ERROR: no soft-tissue peak in [-200, 200] HU\n";
    return false;
  }
  region.SoftTissue = valueOf(peak);

  // Noise: the 90th percentile of |g| over the peak's bin and its neighbours.
  std::vector<double> column(ng, 0.0);
  double total = 0.0;
  for (int j = 0; j < ng; ++j)
  {
    for (int i = peak - 1; i <= peak + 1; ++i)
    {
      column[j] += count(i, j);
    }
    total += column[j];
  }
  double sum = 0.0;
  int jNoise = ng - 1;
  for (int j = 0; j < ng; ++j)
  {
    sum += column[j];
    if (sum >= 0.9 * total)
    {
      jNoise = j;
      break;
    }
  }
  region.NoiseGradient = (jNoise + 1) * bh;

  // The region: from 150 HU above soft tissue (clear of muscle, blood, contrast-enhanced
  // organs' bulk) to 850 HU above it (half-way to dense cortical bone: the boundary arc's top),
  // and |g| at least three times the soft tissue's noise.
  region.V0 = region.SoftTissue + 150.0;
  region.V1 = region.SoftTissue + 850.0;
  region.G0 = 3.0 * region.NoiseGradient;
  double inValues = 0.0, selected = 0.0;
  for (int i = 0; i < nv; ++i)
  {
    if (valueOf(i) < region.V0 || valueOf(i) > region.V1)
    {
      continue;
    }
    for (int j = 0; j < ng; ++j)
    {
      inValues += count(i, j);
      if ((j + 0.5) * bh >= region.G0)
      {
        selected += count(i, j);
      }
    }
  }
  region.SelectedFraction = inValues > 0.0 ? selected / inValues : 0.0;
  return true;
}
}

int TestMedVisDICOMSurfaceScenes(int argc, char* argv[])
{
  std::string data, scene;
  for (int i = 1; i + 1 < argc; ++i)
  {
    if (std::string(argv[i]) == "-D")
    {
      data = argv[i + 1];
    }
    else if (std::string(argv[i]) == "-scene")
    {
      scene = argv[i + 1];
    }
  }
  const std::string folder = data + "/ct-wholebody-tcga-thca";
  if (data.empty() || !std::filesystem::is_directory(folder))
  {
    std::cerr << "SKIPPED: the real DICOM data was not found at '" << folder
              << "' (MEDVIS_DATA_DIR, passed with -D): reported as skipped, not passed.\n";
    return 125;
  }
  auto start = std::chrono::steady_clock::now();
  vtkNew<vtkMedVisDICOMSeriesReader> reader;
  reader->SetDirectoryName(folder.c_str());
  reader->Update();
  vtkImageData* ct = reader->GetOutput();
  if (ct->GetNumberOfPoints() != 512 * 512 * 269)
  {
    std::cerr << "ERROR: the whole-body CT was not read\n";
    return EXIT_FAILURE;
  }
  std::printf("read the CT: %.2f s\n", Seconds(start));

  vtkNew<vtkMedVisRaycastMapper> mapper;
  mapper->SetInputData(ct);
  vtkNew<vtkVolumeProperty> property;
  property->SetInterpolationTypeToLinear();
  property->SetScalarOpacityUnitDistance(2.0);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);

  // The patient table lies behind the back (posterior, +y in LPS): keep y < -45 mm.
  vtkNew<vtkPlane> table;
  table->SetOrigin(0.0, -45.0, 0.0);
  table->SetNormal(0.0, -1.0, 0.0);
  mapper->AddClippingPlane(table);

  if (scene == "skin")
  {
    // The skin: the air/soft-tissue boundary at -500 HU.
    MakeIsoSurface(property, mapper, -500.0, 0.92, 0.7, 0.6);
  }
  else if (scene == "bone")
  {
    // The skeleton: 300 HU lies between soft tissue (~40) and cortical bone (> 1000).
    MakeIsoSurface(property, mapper, 300.0, 1.0, 0.96, 0.88);
  }
  else if (scene == "shaded-bone")
  {
    // Shaded composite with a bone ramp: soft tissue clear, bone from ~200 HU opaque ivory.
    vtkNew<vtkColorTransferFunction> color;
    color->AddRGBPoint(-1024.0, 0.0, 0.0, 0.0);
    color->AddRGBPoint(100.0, 0.6, 0.3, 0.2);
    color->AddRGBPoint(250.0, 0.9, 0.75, 0.6);
    color->AddRGBPoint(1200.0, 1.0, 1.0, 0.95);
    vtkNew<vtkPiecewiseFunction> opacity;
    opacity->AddPoint(-1024.0, 0.0);
    opacity->AddPoint(120.0, 0.0);
    opacity->AddPoint(250.0, 0.3);
    opacity->AddPoint(1200.0, 0.9);
    opacity->AddPoint(3071.0, 0.9);
    property->SetColor(color);
    property->SetScalarOpacity(opacity);
    ShadeSurface(property);
  }
  else if (scene == "drr")
  {
    // A radiograph: every tissue attenuates, mu = MuWater (1 + HU / 1000). MuWater is lowered
    // from water's 0.02 / mm so that ~25 cm of body do not saturate: lungs dark, soft tissue
    // grey, the skeleton white.
    mapper->SetBlendModeToDRR();
    mapper->SetMuWater(0.005);
  }
  else if (scene == "tf2d")
  {
    // The 2D table's axes: values over the window [-1000, 2000] HU, |g| over 0 .. top.
    const double lo = -1000.0, hi = 2000.0;
    mapper->SetWindow(lo, hi);
    const double top = medvistest::TransferFunction2DGradientTop(ct, lo, hi);
    BoundaryRegion region;
    if (!ChooseBoneBoundary(ct, lo, hi, top, region))
    {
      return EXIT_FAILURE;
    }
    std::printf("soft tissue peak %.0f HU, its |g| noise (90th percentile) %.1f HU/mm; 2D TF "
                "region: values [%.0f, %.0f] HU, |g| >= %.1f HU/mm (table top %.1f HU/mm): "
                "%.1f%% of the voxels in those values\n",
      region.SoftTissue, region.NoiseGradient, region.V0, region.V1, region.G0, top,
      100.0 * region.SelectedFraction);
    if (!(region.G0 > 0.0 && region.G0 < top && region.SelectedFraction > 0.0 &&
          region.SelectedFraction < 1.0))
    {
      std::cerr << "ERROR: the boundary region is degenerate\n";
      return EXIT_FAILURE;
    }
    const double ivory[3] = { 1.0, 0.93, 0.8 };
    vtkSmartPointer<vtkImageData> tf = medvistest::MakeBoxTransferFunction2D(128, 64, lo, hi, top,
      region.V0, region.V1, 50.0, region.G0, 1.0e9, 0.25 * region.G0, ivory, 0.4);
    property->SetTransferFunction2D(tf);
    property->SetTransferFunctionMode(vtkVolumeProperty::TF_2D);
    ShadeSurface(property);
    // A coronal cut through the vertebral bodies (which lie at y ~ -155 .. -110 mm in the
    // abdomen; keep y > -130 mm): the cut bones show as their cortical outlines, hollow where
    // a 1D bone ramp would fill them. It also shortens the rays (this mode has no space
    // leaping) to keep the test quick.
    vtkNew<vtkPlane> coronal;
    coronal->SetOrigin(0.0, -130.0, 0.0);
    coronal->SetNormal(0.0, 1.0, 0.0);
    mapper->AddClippingPlane(coronal);
  }
  else
  {
    std::cerr << "ERROR: unknown scene '" << scene << "'\n";
    return EXIT_FAILURE;
  }

  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.0, 0.0, 0.0);
  renderer->AddVolume(volume);
  vtkNew<vtkRenderWindow> window;
  medvistest::SetUpWindow(window, 240, 400);
  window->AddRenderer(renderer);
  double center[3];
  ct->GetCenter(center);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(center);
  camera->SetPosition(center[0], center[1] - 1000.0, center[2]); // anterior: -y in LPS
  camera->SetViewUp(0.0, 0.0, 1.0);
  renderer->ResetCamera();
  camera->Zoom(1.6);
  start = std::chrono::steady_clock::now();
  window->Render();
  window->WaitForCompletion(); // llvmpipe draws lazily: time the finished frame
  std::printf("scene %s: first frame %.2f s\n", scene.c_str(), Seconds(start));
  if (!mapper->GetLastRenderDrew())
  {
    std::cerr << "ERROR: the mapper drew nothing in scene " << scene << "\n";
    return EXIT_FAILURE;
  }
  start = std::chrono::steady_clock::now();
  const int result = medvistest::CompareWithBaseline(argc, argv, window, 0.05);
  std::printf("scene %s: comparison (renders again) %.2f s\n", scene.c_str(), Seconds(start));
  return result;
}
