#include "Private/vtkMedVisBrickResidency.h"

#include "Private/vtkMedVisBrickAtlas.h"

#include <algorithm>
#include <cmath>
#include <queue>
#include <tuple>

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

namespace medvis
{
namespace
{
// Distance from `eye` to the world box of voxel index box [lo, hi] (0 inside).
double DistanceToBox(
  const double m[16], const double lo[3], const double hi[3], const double eye[3])
{
  double wlo[3] = { HUGE_VAL, HUGE_VAL, HUGE_VAL }, whi[3] = { -HUGE_VAL, -HUGE_VAL, -HUGE_VAL };
  for (int corner = 0; corner < 8; ++corner)
  {
    const double i[3] = { corner & 1 ? hi[0] : lo[0], corner & 2 ? hi[1] : lo[1],
      corner & 4 ? hi[2] : lo[2] };
    for (int r = 0; r < 3; ++r)
    {
      // Column-major: element (r, c) at m[c * 4 + r].
      const double w = m[r] * i[0] + m[4 + r] * i[1] + m[8 + r] * i[2] + m[12 + r];
      wlo[r] = std::min(wlo[r], w);
      whi[r] = std::max(whi[r], w);
    }
  }
  double d2 = 0.0;
  for (int r = 0; r < 3; ++r)
  {
    const double d = eye[r] < wlo[r] ? wlo[r] - eye[r] : (eye[r] > whi[r] ? eye[r] - whi[r] : 0.0);
    d2 += d * d;
  }
  return std::sqrt(d2);
}
}

long long AssignLevels(const AtlasLayout& layout, const int dims[3],
  const std::vector<unsigned char>& wanted, const double indexToWorld[16], const double eye[3],
  std::vector<signed char>& levels)
{
  const vtkIdType count = layout.BrickCount();
  levels.clear();
  if (layout.Levels <= 1)
  {
    long long total = 0;
    for (vtkIdType k = 0; k < count; ++k)
    {
      total += wanted.empty() || wanted[k] ? 1 : 0;
    }
    return total;
  }
  const int top = layout.Levels - 1;
  const int* fb = layout.Bricks;
  // Per level: which of its bricks hold a wanted finest brick, and how many wanted children.
  std::vector<std::vector<unsigned char>> any(layout.Levels);
  std::vector<std::vector<int>> children(layout.Levels);
  int grids[8][3];
  for (int l = 0; l < layout.Levels; ++l)
  {
    layout.LevelBricks(l, grids[l]);
    any[l].assign(static_cast<size_t>(layout.LevelBrickCount(l)), 0);
    children[l].assign(any[l].size(), 0);
  }
  auto index = [&](int l, const int b[3])
  { return (static_cast<vtkIdType>(b[2]) * grids[l][1] + b[1]) * grids[l][0] + b[0]; };
  for (vtkIdType k = 0; k < count; ++k)
  {
    if (!(wanted.empty() || wanted[k]))
    {
      continue;
    }
    const int f[3] = { static_cast<int>(k % fb[0]), static_cast<int>((k / fb[0]) % fb[1]),
      static_cast<int>(k / (static_cast<vtkIdType>(fb[0]) * fb[1])) };
    for (int l = 0; l < layout.Levels; ++l)
    {
      const int b[3] = { f[0] >> l, f[1] >> l, f[2] >> l };
      unsigned char& mark = any[l][index(l, b)];
      if (mark)
      {
        break; // its coarser ancestors are marked and counted already
      }
      mark = 1;
      if (l + 1 < layout.Levels)
      {
        const int parent[3] = { b[0] >> 1, b[1] >> 1, b[2] >> 1 };
        ++children[l + 1][index(l + 1, parent)];
      }
    }
  }
  // Every wanted brick at the coarsest level, then refinements by importance.
  long long slots = 0;
  for (const unsigned char mark : any[top])
  {
    slots += mark;
  }
  const long long available = layout.SlotCount();
  if (slots > available)
  {
    return -1;
  }
  // final[l][c]: drawn at level l.
  std::vector<std::vector<unsigned char>> drawnAt(layout.Levels);
  for (int l = 0; l < layout.Levels; ++l)
  {
    drawnAt[l].assign(any[l].size(), 0);
  }
  using Entry = std::tuple<double, int, vtkIdType>; // importance, level, -brick
  std::priority_queue<Entry> queue;
  const int* n = layout.BrickDims;
  auto push = [&](int l, vtkIdType c)
  {
    drawnAt[l][c] = 1;
    if (l == 0)
    {
      return;
    }
    const int b[3] = { static_cast<int>(c % grids[l][0]),
      static_cast<int>((c / grids[l][0]) % grids[l][1]),
      static_cast<int>(c / (static_cast<vtkIdType>(grids[l][0]) * grids[l][1])) };
    double lo[3], hi[3];
    for (int a = 0; a < 3; ++a)
    {
      lo[a] = std::min(static_cast<double>(b[a]) * (n[a] << l), dims[a] - 1.0);
      hi[a] = std::min(static_cast<double>(b[a] + 1) * (n[a] << l), dims[a] - 1.0);
    }
    const double d = DistanceToBox(indexToWorld, lo, hi, eye);
    const double importance = d > 0.0 ? (1 << l) / d : HUGE_VAL;
    queue.emplace(importance, l, -c);
  };
  for (vtkIdType c = 0; c < static_cast<vtkIdType>(any[top].size()); ++c)
  {
    if (any[top][c])
    {
      push(top, c);
    }
  }
  while (!queue.empty())
  {
    const Entry e = queue.top();
    queue.pop();
    const int l = std::get<1>(e);
    const vtkIdType c = -std::get<2>(e);
    const long long cost = children[l][c] - 1;
    if (slots + cost > available)
    {
      continue; // stays at level l; a cheaper brick may still fit
    }
    slots += cost;
    drawnAt[l][c] = 0;
    const int b[3] = { static_cast<int>(c % grids[l][0]),
      static_cast<int>((c / grids[l][0]) % grids[l][1]),
      static_cast<int>(c / (static_cast<vtkIdType>(grids[l][0]) * grids[l][1])) };
    for (int corner = 0; corner < 8; ++corner)
    {
      const int ch[3] = { 2 * b[0] + (corner & 1), 2 * b[1] + ((corner >> 1) & 1),
        2 * b[2] + ((corner >> 2) & 1) };
      if (ch[0] < grids[l - 1][0] && ch[1] < grids[l - 1][1] && ch[2] < grids[l - 1][2])
      {
        const vtkIdType child = index(l - 1, ch);
        if (any[l - 1][child])
        {
          push(l - 1, child);
        }
      }
    }
  }
  // Each wanted finest brick: the level of the one drawn brick that covers it.
  levels.assign(static_cast<size_t>(count), -1);
  for (vtkIdType k = 0; k < count; ++k)
  {
    if (!(wanted.empty() || wanted[k]))
    {
      continue;
    }
    const int f[3] = { static_cast<int>(k % fb[0]), static_cast<int>((k / fb[0]) % fb[1]),
      static_cast<int>(k / (static_cast<vtkIdType>(fb[0]) * fb[1])) };
    for (int l = 0; l < layout.Levels; ++l)
    {
      const int b[3] = { f[0] >> l, f[1] >> l, f[2] >> l };
      if (drawnAt[l][index(l, b)])
      {
        levels[k] = static_cast<signed char>(l);
        break;
      }
    }
  }
  return slots;
}
}
