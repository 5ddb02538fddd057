// Writes the odd CT series that the applications' geometry tests open, with DCMTK (through the
// DICOM tests' generator, MedVisDICOMTestWriter.h), into the build tree at test time:
//
//   MedVisMakeOddSeries OUTDIR [--tilt DEG]
//
// Each series shows a ball of 1000 HU in air (-1000 HU), 96x96 pixels of 1 mm, pixel values
// supersampled 4x4 in-plane, so that a correct volume renders as a round ball from any side:
//
//   OUTDIR/tilted          gantry tilt (default 20 deg) as many scanners write it: axial
//                          ImageOrientationPatient, ImagePositionPatient moving +z by 2 mm and +y
//                          by 2 tan(tilt) mm per slice (slices not perpendicular to the stack);
//                          40 slices, ball of radius 25 mm.
//   OUTDIR/tilted-oblique  the same tilt written as a tilted ImageOrientationPatient (columns
//                          rotated about x) with the positions moving along z only.
//   OUTDIR/uneven          axial slices 1.0 mm apart, but 2.5 mm apart through the middle
//                          (63 slices over 80 mm); ball of radius 20 mm. The wide gaps cross the
//                          ball's equator, where its outline is steep along z and linear
//                          interpolation between slices is exact to 0.1 mm; the caps lie in the
//                          1 mm part. (Caps sampled every 2.5 mm would come out flattened after
//                          any resampling, uniform or not: slices cannot hold what lies between.)
//
// Stacked naively (slice after slice along the normal) the tilted ball is sheared and the uneven
// one stretched. The ball's centre is the patient origin (0, 0, 0) in every series.
#include "MedVisDICOMTestWriter.h"

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

namespace
{
constexpr int Size = 96;      // rows = columns
constexpr double Pixel = 1.0; // mm
constexpr double BallHU = 1000.0;
constexpr double AirHU = -1000.0;

struct Vec
{
  double X, Y, Z;
};
Vec operator+(Vec a, Vec b)
{
  return { a.X + b.X, a.Y + b.Y, a.Z + b.Z };
}
Vec operator*(double s, Vec a)
{
  return { s * a.X, s * a.Y, s * a.Z };
}
double Dot(Vec a, Vec b)
{
  return a.X * b.X + a.Y * b.Y + a.Z * b.Z;
}

// One series: slice k has its first pixel at positions[k]; rows run along `row`, columns along
// `col`. The pixel values sample a ball of `radius` mm at the origin.
bool WriteSeries(const std::string& dir, const std::string& uid, const std::string& description,
  Vec row, Vec col, const std::vector<Vec>& positions, double radius)
{
  const int sub = 4; // in-plane supersampling per axis
  bool ok = true;
  for (size_t k = 0; k < positions.size(); ++k)
  {
    medvisdicom::Image im;
    im.SeriesUID = uid;
    im.Description = description;
    im.Rows = Size;
    im.Columns = Size;
    im.PixelSpacing[0] = Pixel;
    im.PixelSpacing[1] = Pixel;
    const Vec& p = positions[k];
    im.Position[0] = p.X;
    im.Position[1] = p.Y;
    im.Position[2] = p.Z;
    const double orientation[6] = { row.X, row.Y, row.Z, col.X, col.Y, col.Z };
    std::copy(orientation, orientation + 6, im.Orientation);
    im.InstanceNumber = static_cast<int>(k) + 1;
    im.Pixels.resize(static_cast<size_t>(Size) * Size);
    for (int j = 0; j < Size; ++j)
    {
      for (int i = 0; i < Size; ++i)
      {
        int inside = 0;
        for (int sj = 0; sj < sub; ++sj)
        {
          for (int si = 0; si < sub; ++si)
          {
            const double u = (i + (si + 0.5) / sub - 0.5) * Pixel;
            const double v = (j + (sj + 0.5) / sub - 0.5) * Pixel;
            const Vec x = p + u * row + v * col;
            inside += Dot(x, x) <= radius * radius ? 1 : 0;
          }
        }
        const double hu = AirHU + (BallHU - AirHU) * inside / (sub * sub);
        // Stored = HU + 1024 (the writer's default rescale: slope 1, intercept -1024).
        im.Pixels[static_cast<size_t>(j) * Size + i] =
          static_cast<std::uint16_t>(std::lround(hu + 1024.0));
      }
    }
    ok = medvisdicom::Write(dir + "/slice" + std::to_string(1000 + k) + ".dcm", im) && ok;
  }
  return ok;
}

// A tilted stack: slices `gap` mm apart along their normal, each shifted by gap * tan(tilt) along
// the columns. In the orthogonal grid of the first slice (row, col, normal) the ball's centre sits
// at (47.5, 60, 39) mm: inside every slice's field of view, whatever the shift.
bool WriteTilted(const std::string& dir, double tilt, bool obliqueOrientation)
{
  const double t = tilt * M_PI / 180.0;
  const int slices = 40;
  const double gap = 2.0;
  const Vec row = { 1, 0, 0 };
  Vec col = { 0, 1, 0 };
  Vec normal = { 0, 0, 1 };
  if (obliqueOrientation)
  {
    col = { 0, std::cos(t), std::sin(t) };
    normal = { 0, -std::sin(t), std::cos(t) }; // row x col
  }
  const Vec first = -1.0 * (47.5 * row + 60.0 * col + 39.0 * normal);
  std::vector<Vec> positions;
  for (int k = 0; k < slices; ++k)
  {
    // Axial orientation: +gap along z and +gap tan(t) along y. Oblique orientation: the same
    // displacement expressed in the tilted frame, which is gap / cos(t) along z alone.
    positions.push_back(first + (k * gap) * normal + (k * gap * std::tan(t)) * col);
  }
  return WriteSeries(dir,
    obliqueOrientation ? "1.2.826.0.1.3680043.9.7777.902" : "1.2.826.0.1.3680043.9.7777.901",
    "ball, gantry tilt", row, col, positions, 25.0);
}

bool WriteUneven(const std::string& dir)
{
  std::vector<double> z;
  for (int s = -40; s <= -15; ++s)
  {
    z.push_back(s); // -40 .. -15 by 1
  }
  for (int m = 1; m <= 12; ++m)
  {
    z.push_back(-15.0 + 2.5 * m); // -12.5 .. 15 by 2.5
  }
  for (int s = 16; s <= 40; ++s)
  {
    z.push_back(s); // 16 .. 40 by 1
  }
  std::vector<Vec> positions;
  for (double s : z)
  {
    positions.push_back({ -47.5, -47.5, s });
  }
  return WriteSeries(dir, "1.2.826.0.1.3680043.9.7777.903", "ball, uneven spacing", { 1, 0, 0 },
    { 0, 1, 0 }, positions, 20.0);
}
}

int main(int argc, char* argv[])
{
  std::string out;
  double tilt = 20.0;
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    if (arg == "--tilt" && i + 1 < argc)
    {
      tilt = std::atof(argv[++i]);
    }
    else if (out.empty() && arg[0] != '-')
    {
      out = arg;
    }
    else
    {
      out.clear();
      break;
    }
  }
  if (out.empty() || !(tilt > 0.0 && tilt < 45.0))
  {
    std::cerr << "usage: MedVisMakeOddSeries OUTDIR [--tilt DEG (0..45)]\n";
    return EXIT_FAILURE;
  }
  const bool ok = WriteTilted(medvisdicom::Folder(out, "tilted"), tilt, false) &&
    WriteTilted(medvisdicom::Folder(out, "tilted-oblique"), tilt, true) &&
    WriteUneven(medvisdicom::Folder(out, "uneven"));
  if (!ok)
  {
    std::cerr << "MedVisMakeOddSeries: writing the series into " << out << " failed\n";
    return EXIT_FAILURE;
  }
  std::cout << "wrote tilted (" << tilt << " deg), tilted-oblique and uneven series of a ball into "
            << out << std::endl;
  return EXIT_SUCCESS;
}
