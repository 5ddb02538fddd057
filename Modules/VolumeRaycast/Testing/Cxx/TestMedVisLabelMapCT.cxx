// A label map derived from the shared whole-body CT at test time (issue 15 item 8), drawn over
// the CT: labels in colour over the grey CT, one label hidden, the body cut open by a plane;
// compared with its baseline by vtkTesting and numerically (RMSE and largest error over the
// footprint, in 8-bit steps).
//
// The label map, deterministic (our own code, no VTK filter whose defaults might change), on the
// CT's grid shrunk 4 x 4 x 2 (block means, 128 x 128 x 134 voxels of 3.9 x 3.9 x 5 mm):
//  1. HU as vtkDICOMImageReader gives them (it applies the series' rescale slope and intercept).
//  2. Air: HU < -400. Outside air: per axial slice, the air 4-connected within the slice to the
//     slice's border (breadth-first flood fill from every border pixel that is air); per slice,
//     because in 3D the airways connect the lungs to the air outside.
//  3. Body: the largest 6-connected component of what is not outside air (this drops the
//     patient table and anything else not touching the body).
//  4. Labels: 1 lungs = air inside the body (lungs, airways, bowel gas); 2 soft tissue = body
//     with -400 <= HU < 200; 3 bone = body with HU >= 200 (contrast-filled vessels included);
//     4 = what is neither outside air nor body (the table); 0 = outside air.
// Shown with: the property's grey CT functions for labels 0 and 2 (label 2 has no functions of
// its own: the documented fallback), lungs blue, bone ivory, label 4 hidden (opacity 0), and a
// clip plane removing the front half (anterior, -y) so that the lungs and the spine show.
//   TestMedVisLabelMapCT -data <shared/data> -V <baseline.png> -T <dir> -max-rmse R -max-error E
#include "MedVisTestHelpers.h"

#include "vtkColorTransferFunction.h"
#include "vtkDICOMImageReader.h"
#include "vtkImageData.h"
#include "vtkMedVisImageMetrics.h"
#include "vtkMedVisRaycastMapper.h"
#include "vtkPNGReader.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlane.h"
#include "vtkPointData.h"
#include "vtksys/SystemTools.hxx"

#include <cstdio>
#include <cstring>
#include <deque>
#include <string>
#include <vector>

namespace
{
// Block means of 4 x 4 x 2 voxels (the reader's values are HU), as a short image with the CT's
// geometry scaled.
vtkSmartPointer<vtkImageData> ShrinkToHU(vtkDICOMImageReader* reader)
{
  vtkImageData* ct = reader->GetOutput();
  int dims[3];
  ct->GetDimensions(dims);
  double spacing[3], origin[3];
  ct->GetSpacing(spacing);
  ct->GetOrigin(origin);
  const int f[3] = { 4, 4, 2 };
  int out[3];
  for (int a = 0; a < 3; ++a)
  {
    out[a] = dims[a] / f[a];
  }
  vtkNew<vtkImageData> image;
  image->SetDimensions(out);
  image->SetSpacing(spacing[0] * f[0], spacing[1] * f[1], spacing[2] * f[2]);
  // The block's centre stays where its voxels' centres are.
  image->SetOrigin(origin[0] + 0.5 * (f[0] - 1) * spacing[0],
    origin[1] + 0.5 * (f[1] - 1) * spacing[1], origin[2] + 0.5 * (f[2] - 1) * spacing[2]);
  image->AllocateScalars(VTK_SHORT, 1);
  short* dst = static_cast<short*>(image->GetScalarPointer());
  vtkDataArray* src = ct->GetPointData()->GetScalars();
  for (int k = 0; k < out[2]; ++k)
    for (int j = 0; j < out[1]; ++j)
      for (int i = 0; i < out[0]; ++i)
      {
        double sum = 0.0;
        for (int c = 0; c < f[2]; ++c)
          for (int b = 0; b < f[1]; ++b)
            for (int a = 0; a < f[0]; ++a)
            {
              const vtkIdType id =
                (static_cast<vtkIdType>(k * f[2] + c) * dims[1] + (j * f[1] + b)) * dims[0] +
                (i * f[0] + a);
              sum += src->GetComponent(id, 0);
            }
        const double hu = sum / (f[0] * f[1] * f[2]);
        dst[(static_cast<vtkIdType>(k) * out[1] + j) * out[0] + i] =
          static_cast<short>(std::max(-1024.0, std::min(3071.0, std::round(hu))));
      }
  return image;
}

// The label map of the comment at the top.
vtkSmartPointer<vtkImageData> DeriveLabels(vtkImageData* hu)
{
  int d[3];
  hu->GetDimensions(d);
  const vtkIdType n = static_cast<vtkIdType>(d[0]) * d[1] * d[2];
  const short* v = static_cast<const short*>(hu->GetScalarPointer());
  enum : unsigned char
  {
    Unset = 0,
    Outside = 1,
    Body = 2,
    Other = 3
  };
  std::vector<unsigned char> state(n, Unset);
  auto neighbours = [&](vtkIdType id, auto&& visit)
  {
    const int i = static_cast<int>(id % d[0]), j = static_cast<int>((id / d[0]) % d[1]),
              k = static_cast<int>(id / (static_cast<vtkIdType>(d[0]) * d[1]));
    const vtkIdType sy = d[0], sz = static_cast<vtkIdType>(d[0]) * d[1];
    if (i > 0)
      visit(id - 1);
    if (i + 1 < d[0])
      visit(id + 1);
    if (j > 0)
      visit(id - sy);
    if (j + 1 < d[1])
      visit(id + sy);
    if (k > 0)
      visit(id - sz);
    if (k + 1 < d[2])
      visit(id + sz);
  };
  // Outside air: flood fill of each axial slice from its border.
  std::deque<vtkIdType> queue;
  for (vtkIdType id = 0; id < n; ++id)
  {
    const int i = static_cast<int>(id % d[0]), j = static_cast<int>((id / d[0]) % d[1]);
    const bool border = i == 0 || j == 0 || i == d[0] - 1 || j == d[1] - 1;
    if (border && v[id] < -400)
    {
      state[id] = Outside;
      queue.push_back(id);
    }
  }
  while (!queue.empty())
  {
    const vtkIdType id = queue.front();
    queue.pop_front();
    const int i = static_cast<int>(id % d[0]), j = static_cast<int>((id / d[0]) % d[1]);
    const vtkIdType inSlice[4] = { i > 0 ? id - 1 : -1, i + 1 < d[0] ? id + 1 : -1,
      j > 0 ? id - d[0] : -1, j + 1 < d[1] ? id + d[0] : -1 };
    for (vtkIdType m : inSlice)
    {
      if (m >= 0 && state[m] == Unset && v[m] < -400)
      {
        state[m] = Outside;
        queue.push_back(m);
      }
    }
  }
  // Components of the rest; the largest is the body.
  std::vector<int> component(n, -1);
  std::vector<vtkIdType> sizes;
  for (vtkIdType seed = 0; seed < n; ++seed)
  {
    if (state[seed] != Unset || component[seed] >= 0)
    {
      continue;
    }
    const int c = static_cast<int>(sizes.size());
    vtkIdType size = 0;
    component[seed] = c;
    queue.push_back(seed);
    while (!queue.empty())
    {
      const vtkIdType id = queue.front();
      queue.pop_front();
      ++size;
      neighbours(id,
        [&](vtkIdType m)
        {
          if (state[m] == Unset && component[m] < 0)
          {
            component[m] = c;
            queue.push_back(m);
          }
        });
    }
    sizes.push_back(size);
  }
  const int body = static_cast<int>(std::max_element(sizes.begin(), sizes.end()) - sizes.begin());
  vtkNew<vtkImageData> labels;
  labels->CopyStructure(hu);
  labels->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  unsigned char* l = static_cast<unsigned char*>(labels->GetScalarPointer());
  vtkIdType counts[5] = { 0, 0, 0, 0, 0 };
  for (vtkIdType id = 0; id < n; ++id)
  {
    unsigned char label = 0;
    if (state[id] != Outside)
    {
      label = component[id] != body ? 4 : (v[id] < -400 ? 1 : (v[id] < 200 ? 2 : 3));
    }
    l[id] = label;
    ++counts[label];
  }
  std::printf("labels: outside %lld, lungs %lld, soft tissue %lld, bone %lld, other %lld voxels "
              "(%zu components besides outside air)\n",
    static_cast<long long>(counts[0]), static_cast<long long>(counts[1]),
    static_cast<long long>(counts[2]), static_cast<long long>(counts[3]),
    static_cast<long long>(counts[4]), sizes.size());
  return labels;
}

void SetLabel(vtkVolumeProperty* p, int label, double r, double g, double b,
  std::initializer_list<std::pair<double, double>> opacity)
{
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(-1024.0, r, g, b);
  color->AddRGBPoint(3071.0, r, g, b);
  vtkNew<vtkPiecewiseFunction> alpha;
  for (const auto& node : opacity)
  {
    alpha->AddPoint(node.first, node.second);
  }
  p->SetLabelColor(label, color);
  p->SetLabelScalarOpacity(label, alpha);
}
}

int TestMedVisLabelMapCT(int argc, char* argv[])
{
  std::string data, baseline;
  double maxRmse = -1.0, maxError = -1.0;
  for (int i = 1; i + 1 < argc; ++i)
  {
    if (!std::strcmp(argv[i], "-data"))
      data = argv[i + 1];
    else if (!std::strcmp(argv[i], "-V"))
      baseline = argv[i + 1];
    else if (!std::strcmp(argv[i], "-max-rmse"))
      maxRmse = std::atof(argv[i + 1]);
    else if (!std::strcmp(argv[i], "-max-error"))
      maxError = std::atof(argv[i + 1]);
  }
  const std::string ctFolder = data + "/ct-wholebody-tcga-thca";
  if (data.empty() || !vtksys::SystemTools::FileIsDirectory(ctFolder))
  {
    std::cerr << "SKIPPED: the real CT (-data, MEDVIS_DATA_DIR) was not found at " << ctFolder
              << ": reported as skipped, not passed.\n";
    return 125;
  }
  if (baseline.empty() || maxRmse < 0.0 || maxError < 0.0)
  {
    std::cerr << "ERROR: -V, -max-rmse and -max-error are required\n";
    return EXIT_FAILURE;
  }
  vtkNew<vtkDICOMImageReader> reader;
  reader->SetDirectoryName(ctFolder.c_str());
  reader->Update();
  vtkSmartPointer<vtkImageData> hu = ShrinkToHU(reader);
  vtkSmartPointer<vtkImageData> labels = DeriveLabels(hu);

  vtkNew<vtkMedVisRaycastMapper> mapper;
  mapper->SetInputData(hu);
  mapper->SetMaskInput(labels);
  mapper->SetMaskTypeToLabelMap();
  vtkNew<vtkVolumeProperty> property;
  vtkNew<vtkColorTransferFunction> grey;
  grey->AddRGBPoint(-1024.0, 0.0, 0.0, 0.0);
  grey->AddRGBPoint(-200.0, 0.5, 0.5, 0.5);
  grey->AddRGBPoint(300.0, 0.9, 0.9, 0.9);
  grey->AddRGBPoint(1500.0, 1.0, 1.0, 1.0);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(-1024.0, 0.0);
  opacity->AddPoint(-300.0, 0.0);
  opacity->AddPoint(0.0, 0.15);
  opacity->AddPoint(300.0, 0.3);
  opacity->AddPoint(1500.0, 0.5);
  property->SetColor(grey);
  property->SetScalarOpacity(opacity);
  property->SetInterpolationTypeToLinear();
  property->SetScalarOpacityUnitDistance(4.0);
  SetLabel(property, 1, 0.25, 0.5, 1.0, { { -1024.0, 0.02 }, { -600.0, 0.04 }, { 0.0, 0.4 } });
  SetLabel(property, 3, 1.0, 0.85, 0.6, { { -1024.0, 0.0 }, { 100.0, 0.0 }, { 400.0, 0.8 } });
  SetLabel(property, 4, 1.0, 0.0, 0.0, { { -1024.0, 0.0 }, { 3071.0, 0.0 } }); // hidden
  vtkNew<vtkPlane> plane; // removes the front half (-y in the image frame of this series)
  double centre[3];
  hu->GetCenter(centre);
  plane->SetOrigin(centre);
  plane->SetNormal(0.0, 1.0, 0.0);
  mapper->AddClippingPlane(plane);

  medvistest::VolumeScene scene(mapper, property, 200, 280);
  vtkNew<medvistest::ErrorObserver> observer;
  observer->Watch(mapper);
  vtkCamera* camera = scene.Renderer->GetActiveCamera();
  camera->SetFocalPoint(0, 0, 0);
  camera->SetPosition(0.3, -1.0, 0.15);
  camera->SetViewUp(0, 0, -1);
  scene.Renderer->ResetCamera();
  scene.Renderer->GetActiveCamera()->Zoom(1.5);
  scene.Window->Render();
  CHECK(mapper->GetLastRenderDrew() && observer->Errors == 0);

  if (medvistest::CompareWithBaseline(argc, argv, scene.Window, 0.05) != EXIT_SUCCESS)
  {
    return EXIT_FAILURE;
  }
  vtkNew<vtkPNGReader> png;
  if (!png->CanReadFile(baseline.c_str()))
  {
    std::cerr << "ERROR: cannot read the baseline " << baseline << "\n";
    return EXIT_FAILURE;
  }
  png->SetFileName(baseline.c_str());
  png->Update();
  vtkNew<vtkMedVisImageMetrics> metrics;
  const bool compared = metrics->Compare(medvistest::Capture(scene.Window), png->GetOutput());
  const double rmse = 255.0 * metrics->GetRMSE(), worst = 255.0 * metrics->GetMaximumError();
  std::printf("against %s: RMSE %.4f/255 (bound %g), max %.1f/255 (bound %g), footprint %lld\n",
    baseline.c_str(), rmse, maxRmse, worst, maxError,
    static_cast<long long>(metrics->GetNumberOfFootprintPixels()));
  MEDVIS_CHECK_MSG(compared && metrics->GetNumberOfFootprintPixels() > 1000 && rmse <= maxRmse &&
      worst <= maxError,
    "numeric comparison with the baseline");
  return medvistest::Failures() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
