// vtkMedVisDICOMSeriesReader reads pieces (issue 17: ParaView's ranks): a piece request decodes
// only the slices of its update extent (ghosts included), keeps only its rectangle of each, and
// its values equal the whole read's at the same indices. Generated series (the pattern
// HU = 100 k + 10 j + i: each voxel says where it comes from): single-frame files, one
// multi-frame file, a resampled stack (no pieces: piece 0 reads the whole, the others are empty),
// and with -D the real whole-body CT when it is there (2 and 4 pieces, two ghost levels). Each
// both ways: the executive's block pieces, and slab pieces (SlabPiecesOn: whole slices, the
// reader cuts the piece and marks its ghost slices itself, as ParaView's proxy asks).
#include "MedVisDICOMTestWriter.h"
#include "MedVisTestHelpers.h" // ErrorObserver

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkMedVisDICOMSeriesReader.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"

#include <array>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

namespace
{
using medvisdicom::Image;

std::vector<Image> Stack(int n, double gap)
{
  std::vector<Image> stack;
  for (int k = 0; k < n; ++k)
  {
    Image im;
    im.Rows = 9;
    im.Columns = 7;
    im.Position[0] = -10;
    im.Position[1] = 20;
    im.Position[2] = 100 + k * gap;
    im.Pixels = medvisdicom::Pattern(im, k);
    im.InstanceNumber = n - k;
    stack.push_back(im);
  }
  return stack;
}

std::string ExtentText(const int e[6])
{
  std::string s;
  for (int i = 0; i < 6; ++i)
  {
    s += (i ? " " : "") + std::to_string(e[i]);
  }
  return s;
}

// Every voxel of `piece` equals `whole`'s at the same structured index.
bool SameValues(vtkImageData* piece, vtkImageData* whole, std::string& where)
{
  int e[6];
  piece->GetExtent(e);
  if (piece->GetScalarType() == whole->GetScalarType())
  {
    // Same type: row by row as bytes (the real CT has 70 million voxels); a row that differs is
    // then looked at voxel by voxel below.
    const size_t rowBytes = static_cast<size_t>(e[1] - e[0] + 1) * piece->GetScalarSize();
    bool same = true;
    for (int k = e[4]; same && k <= e[5]; ++k)
      for (int j = e[2]; same && j <= e[3]; ++j)
        same = std::memcmp(piece->GetScalarPointer(e[0], j, k), whole->GetScalarPointer(e[0], j, k),
                 rowBytes) == 0;
    if (same)
    {
      return true;
    }
  }
  for (int k = e[4]; k <= e[5]; ++k)
    for (int j = e[2]; j <= e[3]; ++j)
      for (int i = e[0]; i <= e[1]; ++i)
      {
        const double a = piece->GetScalarComponentAsDouble(i, j, k, 0);
        const double b = whole->GetScalarComponentAsDouble(i, j, k, 0);
        if (a != b)
        {
          where = "voxel (" + std::to_string(i) + "," + std::to_string(j) + "," +
            std::to_string(k) + ") = " + std::to_string(a) + ", whole " + std::to_string(b);
          return false;
        }
      }
  return true;
}

// Reads `dir` whole, then as `pieces` pieces with `ghosts` ghost levels: each piece's values
// equal the whole's, it decoded only its own slices, the pieces' owned cells tile the whole, and
// every piece has the same scalar type. `slabs`: slab pieces (SlabPiecesOn), each of whole
// slices, its ghosts whole slices too, and it decoded at most its share of the slices plus the
// ghost slices on each side: the pieces together decode the stack once, plus per cut the plane
// two neighbours share and the ghost slices on both sides.
void CheckPieces(medvisdicom::Checker& check, const std::string& name, const std::string& dir,
  int pieces, int ghosts, medvistest::ErrorObserver* obs, bool slabs = false)
{
  vtkNew<vtkMedVisDICOMSeriesReader> whole;
  obs->Watch(whole);
  whole->SetDirectoryName(dir.c_str());
  whole->Update();
  vtkImageData* all = whole->GetOutput();
  int wholeExt[6];
  all->GetExtent(wholeExt);
  const int stackSlices = wholeExt[5] - wholeExt[4] + 1;
  check(all->GetNumberOfPoints() > 0 && whole->GetNumberOfDecodedSlices() == stackSlices,
    name + ": the whole read decodes every slice (" +
      std::to_string(whole->GetNumberOfDecodedSlices()) + " of " + std::to_string(stackSlices) +
      ")");
  vtkIdType ownedCells = 0;
  int pieceType = -1;
  int decodedSum = 0;
  // More pieces than cells along the slices: vtkExtentTranslator cuts blocks from there on.
  const bool slabOnly = slabs && pieces <= stackSlices - 1;
  for (int p = 0; p < pieces; ++p)
  {
    vtkNew<vtkMedVisDICOMSeriesReader> reader;
    obs->Watch(reader);
    reader->SetDirectoryName(dir.c_str());
    reader->SetSlabPieces(slabs);
    reader->UpdatePiece(p, pieces, ghosts);
    vtkImageData* piece = reader->GetOutput();
    const std::string what =
      name + (slabs ? " slab" : "") + " piece " + std::to_string(p) + "/" + std::to_string(pieces);
    int e[6];
    piece->GetExtent(e);
    check(piece->GetNumberOfPoints() > 0, what + ": not empty");
    if (piece->GetNumberOfPoints() == 0)
    {
      continue;
    }
    bool inside = true;
    for (int a = 0; a < 3; ++a)
    {
      inside = inside && e[2 * a] >= wholeExt[2 * a] && e[2 * a + 1] <= wholeExt[2 * a + 1];
    }
    check(inside && !std::equal(e, e + 6, wholeExt),
      what + ": a strict sub-extent of the whole (" + ExtentText(e) + ")");
    check(reader->GetNumberOfDecodedSlices() == e[5] - e[4] + 1,
      what + ": decoded only its " + std::to_string(e[5] - e[4] + 1) + " slices (decoded " +
        std::to_string(reader->GetNumberOfDecodedSlices()) + ")");
    std::string where;
    check(SameValues(piece, all, where), what + ": values equal the whole read's: " + where);
    check(pieceType < 0 || piece->GetScalarType() == pieceType, what + ": same type as piece 0");
    pieceType = piece->GetScalarType();
    check(piece->GetScalarType() == vtkImageData::GetScalarType(reader->GetOutputInformation(0)),
      what + ": the type UpdateInformation predicted");
    check(piece->GetFieldData()->GetAbstractArray("PatientMatrix") != nullptr,
      what + ": metadata as field data");
    vtkDataArray* decoded = piece->GetFieldData()->GetArray("NumberOfDecodedSlices");
    check(decoded && decoded->GetNumberOfTuples() == 1 &&
        decoded->GetTuple1(0) == reader->GetNumberOfDecodedSlices(),
      what + ": the count of decoded slices in field data");
    decodedSum += reader->GetNumberOfDecodedSlices();
    if (slabOnly)
    {
      check(
        e[0] == wholeExt[0] && e[1] == wholeExt[1] && e[2] == wholeExt[2] && e[3] == wholeExt[3],
        what + ": whole slices (" + ExtentText(e) + ")");
      const int share = (stackSlices - 1 + pieces - 1) / pieces + 1; // points of the largest slab
      check(reader->GetNumberOfDecodedSlices() <= share + 2 * ghosts,
        what + ": decoded " + std::to_string(reader->GetNumberOfDecodedSlices()) +
          " slices, at most its share " + std::to_string(share) + " and " + std::to_string(ghosts) +
          " ghost slices on each side");
    }
    // The executive marks the ghost cells; the owned ones of all pieces make the whole once.
    auto* g = vtkUnsignedCharArray::SafeDownCast(
      piece->GetCellData()->GetArray(vtkDataSetAttributes::GhostArrayName()));
    check(ghosts == 0 || g != nullptr, what + ": a cell ghost array");
    vtkIdType owned = piece->GetNumberOfCells();
    if (g)
    {
      owned = 0;
      for (vtkIdType c = 0; c < g->GetNumberOfTuples(); ++c)
      {
        owned += (g->GetValue(c) & vtkDataSetAttributes::DUPLICATECELL) ? 0 : 1;
      }
      if (slabOnly)
      {
        // A slab's ghosts are whole layers of cells: the mark depends on k only.
        const vtkIdType layer = vtkIdType(e[1] - e[0]) * (e[3] - e[2]);
        bool layers = layer > 0 && g->GetNumberOfTuples() % layer == 0;
        for (vtkIdType c = 0; layers && c < g->GetNumberOfTuples(); ++c)
        {
          layers = (g->GetValue(c) & vtkDataSetAttributes::DUPLICATECELL) ==
            (g->GetValue(c - c % layer) & vtkDataSetAttributes::DUPLICATECELL);
        }
        check(layers, what + ": the ghost cells are whole layers of cells");
      }
    }
    ownedCells += owned;
  }
  check(ownedCells == all->GetNumberOfCells(),
    name + (slabs ? " slabs" : "") + ": the pieces' own cells tile the whole (" +
      std::to_string(ownedCells) + " of " + std::to_string(all->GetNumberOfCells()) + ")");
  if (slabOnly)
  {
    const int bound = stackSlices + (pieces - 1) * (1 + 2 * ghosts);
    check(decodedSum <= bound,
      name + " slabs: " + std::to_string(pieces) + " pieces decoded " + std::to_string(decodedSum) +
        " slices together, at most " + std::to_string(bound));
    std::cout << name << ": " << pieces << " slab pieces, " << ghosts << " ghost levels: decoded "
              << decodedSum << " slices together (stack " << stackSlices << ")\n";
  }
}
}

int TestMedVisDICOMSeriesPieces(int argc, char* argv[])
{
  medvisdicom::Checker check;
  const std::string root = medvisdicom::Folder(medvisdicom::TempRoot(argc, argv), "dicom-pieces");
  vtkNew<medvistest::ErrorObserver> obs;

  // Single-frame files: 2, 3 and 4 pieces, with and without ghosts.
  {
    const std::string dir = medvisdicom::Folder(root, "stack");
    std::vector<Image> stack = Stack(12, 2.0);
    for (size_t k = 0; k < stack.size(); ++k)
    {
      check(medvisdicom::Write(dir + "/im" + std::to_string(k) + ".dcm", stack[k]), "write stack");
    }
    for (int pieces : { 2, 3, 4 })
    {
      CheckPieces(check, "stack", dir, pieces, 1, obs);
      CheckPieces(check, "stack", dir, pieces, 1, obs, true);
    }
    CheckPieces(check, "stack without ghosts", dir, 2, 0, obs);
    CheckPieces(check, "stack without ghosts", dir, 2, 0, obs, true);
    // More slab pieces than cells along the slices: the split falls back to blocks there.
    CheckPieces(check, "stack, 16 pieces", dir, 16, 1, obs, true);

    // An explicit update extent cut in-plane: only its rectangle of its slices.
    vtkNew<vtkMedVisDICOMSeriesReader> reader;
    reader->SetDirectoryName(dir.c_str());
    reader->UpdateExtent(std::array<int, 6>{ 2, 5, 1, 3, 4, 6 }.data());
    int e[6];
    reader->GetOutput()->GetExtent(e);
    check(
      ExtentText(e) == "2 5 1 3 4 6", "rectangle: the extent asked for (" + ExtentText(e) + ")");
    check(reader->GetNumberOfDecodedSlices() == 3, "rectangle: 3 slices decoded");
    bool pattern = reader->GetOutput()->GetNumberOfPoints() == 4 * 3 * 3;
    for (int k = e[4]; pattern && k <= e[5]; ++k)
      for (int j = e[2]; j <= e[3]; ++j)
        for (int i = e[0]; i <= e[1]; ++i)
          pattern = pattern &&
            reader->GetOutput()->GetScalarComponentAsDouble(i, j, k, 0) == 100 * k + 10 * j + i;
    check(pattern, "rectangle: each voxel from its slice, row and column");
  }

  // One multi-frame (enhanced CT) file: the frames of the piece only.
  {
    const std::string dir = medvisdicom::Folder(root, "multiframe");
    Image im;
    im.Rows = 9;
    im.Columns = 7;
    std::vector<std::vector<double>> positions;
    for (int k = 0; k < 10; ++k)
    {
      positions.push_back({ -10.0, 20.0, 100.0 + 2.0 * k });
      const std::vector<std::uint16_t> frame = medvisdicom::Pattern(im, k);
      im.Pixels.insert(im.Pixels.end(), frame.begin(), frame.end());
    }
    check(medvisdicom::WriteEnhanced(dir + "/enhanced.dcm", im, positions), "write multi-frame");
    CheckPieces(check, "multi-frame", dir, 3, 1, obs);
    CheckPieces(check, "multi-frame", dir, 3, 1, obs, true);
  }

  // Uneven spacing resampled: each output slice mixes two stored ones, so no pieces: piece 0
  // reads the whole volume, piece 1 is empty (the executive does not run the reader for it).
  {
    const std::string dir = medvisdicom::Folder(root, "resampled");
    std::vector<Image> stack;
    const double z[] = { 0, 2, 4, 8, 10, 12 };
    for (int k = 0; k < 6; ++k)
    {
      Image im;
      im.Position[2] = z[k];
      im.Pixels = medvisdicom::Pattern(im, k);
      stack.push_back(im);
      check(medvisdicom::Write(dir + "/im" + std::to_string(k) + ".dcm", im), "write uneven");
    }
    for (int p = 0; p < 2; ++p)
    {
      vtkNew<vtkMedVisDICOMSeriesReader> reader;
      reader->SetDirectoryName(dir.c_str());
      reader->ResampleToUniformSpacingOn();
      reader->UpdatePiece(p, 2, 1);
      const vtkIdType points = reader->GetOutput()->GetNumberOfPoints();
      check(reader->GetOutputInformation(0)->Has(vtkAlgorithm::CAN_PRODUCE_SUB_EXTENT()) == 0,
        "resampled: no sub-extents offered");
      check(p == 0 ? points == 5 * 6 * 7 : points == 0,
        "resampled piece " + std::to_string(p) + ": " + std::to_string(points) +
          " points (piece 0: the whole 5 x 6 x 7 grid, piece 1: none)");
    }
  }
  check(obs->Errors == 0, "no error: " + obs->LastError);

  // The real CT, when the data folder is given and holds it.
  std::string data;
  for (int i = 1; i + 1 < argc; ++i)
  {
    if (std::string(argv[i]) == "-D")
    {
      data = argv[i + 1];
    }
  }
  const std::filesystem::path ct = std::filesystem::path(data) / "ct-wholebody-tcga-thca";
  if (!data.empty() && std::filesystem::is_directory(ct))
  {
    for (int pieces : { 2, 4 })
    {
      CheckPieces(check, "real CT", ct.string(), pieces, 2, obs);
      CheckPieces(check, "real CT", ct.string(), pieces, 2, obs, true);
    }
  }
  else
  {
    std::cout << "real CT not found under '" << data << "': generated series only\n";
  }
  return check.Failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
