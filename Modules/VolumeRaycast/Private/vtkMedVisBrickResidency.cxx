#include "Private/vtkMedVisBrickResidency.h"

#include "Private/vtkMedVisBrickAtlas.h"

namespace medvis
{
long long WantedBricks(const vtkMedVisBrickAtlas& atlas,
  const vtkMedVisBrickProxy::Visibility* visibility, bool gradients,
  std::vector<unsigned char>& wanted)
{
  const AtlasLayout& layout = atlas.GetLayout();
  const vtkIdType count = layout.BrickCount();
  wanted.clear();
  if (!visibility)
  {
    return count;
  }
  std::vector<unsigned char> visible(static_cast<size_t>(count), 0);
  for (vtkIdType k = 0; k < count; ++k)
  {
    double lo, hi;
    atlas.GetBrickRange(k, lo, hi);
    visible[k] = vtkMedVisBrickProxy::BrickMayBeVisible(*visibility, lo, hi) ? 1 : 0;
  }
  wanted = visible;
  if (gradients)
  {
    const int* n = layout.Bricks;
    for (vtkIdType k = 0; k < count; ++k)
    {
      if (!visible[k])
      {
        continue;
      }
      const int b[3] = { static_cast<int>(k % n[0]), static_cast<int>((k / n[0]) % n[1]),
        static_cast<int>(k / (static_cast<vtkIdType>(n[0]) * n[1])) };
      for (int a = 0; a < 3; ++a)
      {
        for (int side = -1; side <= 1; side += 2)
        {
          int c[3] = { b[0], b[1], b[2] };
          c[a] += side;
          if (c[a] >= 0 && c[a] < n[a])
          {
            wanted[(static_cast<vtkIdType>(c[2]) * n[1] + c[1]) * n[0] + c[0]] = 1;
          }
        }
      }
    }
  }
  long long total = 0;
  for (const unsigned char w : wanted)
  {
    total += w;
  }
  return total;
}
}
