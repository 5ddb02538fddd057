// Pieces of one volume drawn apart and composited, as ParaView's ranks are (issue 17, item 3),
// without ParaView. The head phantom is cut in two along x; each piece keeps one ghost layer of
// its neighbour's cells (marked in the cell ghost array, as VTK's pipeline marks them), the mapper
// keeps the ghosts in the texture (gradients, interpolation) and limits its rays to the piece's
// own cells. Each piece is drawn alone with the global sample lattice on, read back as 8-bit
// premultiplied RGBA (what IceT composites), and the two are blended front to back on the CPU:
// the result must equal the whole volume drawn in one piece within issue 17's bound (max 2/255).
// Pieces without ghosts (one-sided gradients at the cut) and pieces without the lattice (each
// piece restarts its samples at its entry) are measured too and must be worse, so the test shows
// what each of the two parts does.
// The lattice itself: the head with its outer air trimmed away (a box that starts elsewhere, the
// same data in the same place) samples the same points as the whole head with the lattice on (the
// two pictures agree), and different points without it (they differ).
#include "MedVisTestHelpers.h"

#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkDataSetAttributes.h"
#include "vtkImageData.h"
#include "vtkMedVisHeadPhantomSource.h"
#include "vtkMedVisRaycastMapper.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkWindowToImageFilter.h"

#include "Private/vtkMedVisGhostExtent.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace
{
constexpr int Size = 160;
constexpr int Dim = 64;
constexpr int Cut = 32; // the point plane both pieces share (x index)

// 8-bit premultiplied RGBA of the window's back buffer, as floats in [0, 1].
std::vector<double> CaptureRGBA(vtkRenderWindow* window)
{
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGBA();
  grab->ReadFrontBufferOff();
  grab->ShouldRerenderOff();
  grab->Update();
  vtkDataArray* scalars = grab->GetOutput()->GetPointData()->GetScalars();
  std::vector<double> out(static_cast<size_t>(scalars->GetNumberOfValues()));
  for (vtkIdType i = 0; i < scalars->GetNumberOfValues(); ++i)
  {
    out[static_cast<size_t>(i)] = scalars->GetVariantValue(i).ToDouble() / 255.0;
  }
  return out;
}

// Front over back, premultiplied, per pixel.
std::vector<double> Over(const std::vector<double>& front, const std::vector<double>& back)
{
  std::vector<double> out(front.size());
  for (size_t p = 0; p + 3 < front.size(); p += 4)
  {
    const double keep = 1.0 - front[p + 3];
    for (size_t c = 0; c < 4; ++c)
    {
      out[p + c] = front[p + c] + keep * back[p + c];
    }
  }
  return out;
}

struct Difference
{
  double Max = 0.0;  // 8-bit steps, largest channel
  double Mean = 0.0; // 8-bit steps, over every channel of every pixel
};

// The composite would be rounded to 8 bits when written: compare in whole steps.
Difference Compare(const std::vector<double>& a, const std::vector<double>& b)
{
  Difference d;
  double sum = 0.0;
  for (size_t i = 0; i < a.size(); ++i)
  {
    const double e = std::abs(std::round(255.0 * a[i]) - std::round(255.0 * b[i]));
    d.Max = std::max(d.Max, e);
    sum += e;
  }
  d.Mean = a.empty() ? 0.0 : sum / static_cast<double>(a.size());
  return d;
}

// The part of `whole` over the point extent `extent`; with `own` (its non-ghost extent) the cells
// outside `own` are marked as ghosts, as VTK's pipeline marks a piece delivered with ghosts.
vtkSmartPointer<vtkImageData> Piece(vtkImageData* whole, const int extent[6], const int* own)
{
  auto piece = vtkSmartPointer<vtkImageData>::New();
  piece->DeepCopy(whole);
  piece->Crop(extent);
  if (own)
  {
    int zero[6];
    std::copy(own, own + 6, zero);
    piece->GenerateGhostArray(zero, true);
  }
  return piece;
}

struct Drawer
{
  vtkNew<vtkMedVisRaycastMapper> Mapper;
  vtkNew<vtkVolumeProperty> Property;
  vtkNew<vtkVolume> Volume;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkRenderWindow> Window;
  double ClippingRange[2] = { 0.0, 0.0 };

  Drawer(vtkImageData* whole, bool shade)
  {
    medvistest::MakeHeadProperty(this->Property);
    this->Property->SetShade(shade ? 1 : 0);
    this->Mapper->SetInputData(whole);
    // A step that is no whole fraction of a voxel: pieces that restart their samples at their
    // entry then sample other points than the whole volume does.
    this->Mapper->AutoAdjustSampleDistancesOff();
    this->Mapper->SetSampleDistance(0.7 * whole->GetSpacing()[0]);
    this->Volume->SetMapper(this->Mapper);
    this->Volume->SetProperty(this->Property);
    this->Renderer->AddVolume(this->Volume);
    this->Renderer->SetBackground(0.0, 0.0, 0.0);
    this->Renderer->SetBackgroundAlpha(0.0);
    medvistest::SetUpWindow(this->Window, Size, Size);
    this->Window->SetAlphaBitPlanes(1);
    this->Window->AddRenderer(this->Renderer);
    medvistest::FrameHead(this->Renderer);
    // One near and far plane for every piece (ParaView gives every rank the whole's): the
    // lattice counts its steps from the near plane.
    this->Renderer->GetActiveCamera()->GetClippingRange(this->ClippingRange);
  }

  // `nearFar` scales the near and far planes' distances (1: the whole volume's).
  std::vector<double> Draw(vtkImageData* image, bool lattice, double nearScale = 1.0)
  {
    this->Mapper->SetInputData(image);
    this->Mapper->SetGlobalSampleLattice(lattice ? 1 : 0);
    const double wanted[2] = { nearScale * this->ClippingRange[0],
      (2.0 - nearScale) * this->ClippingRange[1] };
    this->Renderer->GetActiveCamera()->SetClippingRange(wanted);
    this->Window->Render();
    double range[2];
    this->Renderer->GetActiveCamera()->GetClippingRange(range);
    MEDVIS_CHECK_MSG(
      range[0] == wanted[0] && range[1] == wanted[1], "the clipping range stayed the one set");
    return CaptureRGBA(this->Window);
  }

  // Which piece is in front: the one on the camera's side of the cut plane (x world).
  bool LowPieceInFront(vtkImageData* whole)
  {
    double cutX = whole->GetOrigin()[0] + Cut * whole->GetSpacing()[0];
    return this->Renderer->GetActiveCamera()->GetPosition()[0] < cutX;
  }
};

// How many outer layers of `image` (up to 8, the same on every side) hold only values of zero
// opacity: trimming them changes what is drawn nowhere, only where the box starts.
int AirLayers(vtkImageData* image, vtkVolumeProperty* property)
{
  vtkPiecewiseFunction* opacity = property->GetScalarOpacity();
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  int dims[3];
  image->GetDimensions(dims);
  for (int t = 0; t < 8; ++t)
  {
    for (int k = 0; k < dims[2]; ++k)
    {
      for (int j = 0; j < dims[1]; ++j)
      {
        for (int i = 0; i < dims[0]; ++i)
        {
          const int border =
            std::min({ i, j, k, dims[0] - 1 - i, dims[1] - 1 - j, dims[2] - 1 - k });
          if (border == t &&
            opacity->GetValue(scalars->GetTuple1(i + dims[0] * (j + dims[1] * k))) > 0.0)
          {
            return t;
          }
        }
      }
    }
  }
  return 8;
}

void Report(const char* what, const Difference& d)
{
  std::printf("%-58s max %3.0f/255, mean %.4f/255\n", what, d.Max, d.Mean);
}

void CheckGhostExtent(vtkImageData* whole)
{
  // The helper recovers the own extent from the ghost array (and knows no ghosts without one).
  const int extent[6] = { Cut - 1, Dim - 1, 0, Dim - 1, 0, Dim - 1 };
  const int own[6] = { Cut, Dim - 1, 0, Dim - 1, 0, Dim - 1 };
  vtkSmartPointer<vtkImageData> piece = Piece(whole, extent, own);
  int found[6];
  MEDVIS_CHECK_MSG(medvis::NonGhostExtent(piece, found), "a piece with ghosts has a ghost array");
  MEDVIS_CHECK_MSG(std::equal(found, found + 6, own),
    "the own extent " << found[0] << ".." << found[1] << ", " << found[2] << ".." << found[3]
                      << ", " << found[4] << ".." << found[5]);
  vtkSmartPointer<vtkImageData> plain = Piece(whole, extent, nullptr);
  MEDVIS_CHECK_MSG(!medvis::NonGhostExtent(plain, found) && std::equal(found, found + 6, extent),
    "without a ghost array the whole extent");
  // Point ghosts only (another source's convention): the owned points' box.
  vtkNew<vtkImageData> points;
  points->DeepCopy(plain);
  vtkNew<vtkUnsignedCharArray> ghosts;
  ghosts->SetName(vtkDataSetAttributes::GhostArrayName());
  ghosts->SetNumberOfTuples(points->GetNumberOfPoints());
  int dims[3];
  points->GetDimensions(dims);
  for (vtkIdType id = 0; id < points->GetNumberOfPoints(); ++id)
  {
    const bool ghost = id % dims[0] == 0; // the x = Cut - 1 plane
    ghosts->SetValue(id, ghost ? vtkDataSetAttributes::DUPLICATEPOINT : 0);
  }
  points->GetPointData()->AddArray(ghosts);
  MEDVIS_CHECK_MSG(medvis::NonGhostExtent(points, found) && std::equal(found, found + 6, own),
    "the owned points' extent from a point ghost array");
}
}

int TestMedVisGhostPieces(int, char*[])
{
  vtkNew<vtkMedVisHeadPhantomSource> source;
  source->SetDimensions(Dim, Dim, Dim);
  source->Update();
  vtkImageData* whole = source->GetOutput();
  CheckGhostExtent(whole);

  // Two ghost layers (what the representation requests): a shaded piece's end sample on the
  // lattice lies up to one step beyond its cut, and its gradient reaches one voxel further.
  const int lowExtent[6] = { 0, Cut + 2, 0, Dim - 1, 0, Dim - 1 };
  const int lowOwn[6] = { 0, Cut, 0, Dim - 1, 0, Dim - 1 };
  const int highExtent[6] = { Cut - 2, Dim - 1, 0, Dim - 1, 0, Dim - 1 };
  const int highOwn[6] = { Cut, Dim - 1, 0, Dim - 1, 0, Dim - 1 };
  vtkSmartPointer<vtkImageData> lowGhost = Piece(whole, lowExtent, lowOwn);
  vtkSmartPointer<vtkImageData> highGhost = Piece(whole, highExtent, highOwn);
  const int lowExtent1[6] = { 0, Cut + 1, 0, Dim - 1, 0, Dim - 1 };
  const int highExtent1[6] = { Cut - 1, Dim - 1, 0, Dim - 1, 0, Dim - 1 };
  vtkSmartPointer<vtkImageData> lowGhost1 = Piece(whole, lowExtent1, lowOwn);
  vtkSmartPointer<vtkImageData> highGhost1 = Piece(whole, highExtent1, highOwn);
  vtkSmartPointer<vtkImageData> lowPlain = Piece(whole, lowOwn, nullptr);
  vtkSmartPointer<vtkImageData> highPlain = Piece(whole, highOwn, nullptr);

  for (const bool shade : { false, true })
  {
    Drawer drawer(whole, shade);
    const bool lowFront = drawer.LowPieceInFront(whole);
    auto composite = [&](vtkImageData* low, vtkImageData* high, bool lattice)
    {
      const std::vector<double> a = drawer.Draw(low, lattice);
      const std::vector<double> b = drawer.Draw(high, lattice);
      return lowFront ? Over(a, b) : Over(b, a);
    };
    const std::vector<double> reference = drawer.Draw(whole, true);
    const char* mode = shade ? "shaded" : "composite";
    char label[128];

    const Difference ghosted = Compare(composite(lowGhost, highGhost, true), reference);
    std::snprintf(label, sizeof label, "%s: ghosts + lattice, composited vs whole", mode);
    Report(label, ghosted);
    MEDVIS_CHECK_MSG(ghosted.Max <= 2.0, label << ": max " << ghosted.Max << "/255 > 2/255");

    const Difference oneLayer = Compare(composite(lowGhost1, highGhost1, true), reference);
    std::snprintf(label, sizeof label, "%s: one ghost layer + lattice, composited vs whole", mode);
    Report(label, oneLayer);
    if (!shade)
    {
      // Without gradients one layer is enough (the end sample's interpolation stays inside it).
      MEDVIS_CHECK_MSG(oneLayer.Max <= 2.0, label << ": max " << oneLayer.Max << "/255 > 2/255");
    }

    const Difference noLattice = Compare(composite(lowGhost, highGhost, false), reference);
    std::snprintf(label, sizeof label, "%s: ghosts, no lattice, composited vs whole", mode);
    Report(label, noLattice);
    MEDVIS_CHECK_MSG(noLattice.Max > 2.0,
      label << ": without the lattice the seam should show (max " << noLattice.Max << "/255)");

    const Difference noGhosts = Compare(composite(lowPlain, highPlain, true), reference);
    std::snprintf(label, sizeof label, "%s: lattice, no ghosts, composited vs whole", mode);
    Report(label, noGhosts);
    if (shade)
    {
      // One-sided gradients at the cut: only shading sees the missing neighbours.
      MEDVIS_CHECK_MSG(noGhosts.Max > 2.0,
        label << ": without ghosts the shaded seam should show (max " << noGhosts.Max << "/255)");
    }
  }

  // The lattice itself: the same head with its outer layers of air (zero opacity) trimmed away.
  {
    Drawer drawer(whole, false);
    // One layer of air stays inside the trimmed box: its face and the samples next to it see
    // nothing but air, so only where the box starts differs (a face's own exact sample and its
    // neighbours' trapezoidal weights would differ where the face touched the head).
    const int t = AirLayers(whole, drawer.Property) - 1;
    std::printf("trimming %d layers of air from every side\n", t);
    MEDVIS_CHECK_MSG(t >= 1, "the phantom has air around it to trim (" << t << " layers)");
    const int trim[6] = { t, Dim - 1 - t, t, Dim - 1 - t, t, Dim - 1 - t };
    vtkSmartPointer<vtkImageData> trimmed = Piece(whole, trim, nullptr);
    const Difference on = Compare(drawer.Draw(trimmed, true), drawer.Draw(whole, true));
    const Difference off = Compare(drawer.Draw(trimmed, false), drawer.Draw(whole, false));
    Report("lattice on: trimmed box vs whole box", on);
    Report("lattice off: trimmed box vs whole box", off);
    MEDVIS_CHECK_MSG(on.Max <= 1.0, "with the lattice the trimmed box samples the whole's points");
    MEDVIS_CHECK_MSG(off.Max > 2.0, "without it the trimmed box samples other points");
    // The lattice counts from the eye, not from the near plane: ParaView's parallel path gives
    // other near and far planes than one rank does (IceT's projection), the samples stay put.
    const Difference nearFar = Compare(drawer.Draw(whole, true, 0.7), drawer.Draw(whole, true));
    Report("lattice on: near plane 30% closer, far 30% farther", nearFar);
    MEDVIS_CHECK_MSG(nearFar.Max <= 1.0, "the lattice does not move with the clipping range");
  }

  std::printf("%d checks, %d failed\n", medvistest::Checks(), medvistest::Failures());
  return medvistest::Failures() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
