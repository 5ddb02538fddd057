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
// Distance from `eye` to the world box of voxel index box [lo, hi] (0 inside), and whether the
// box may be in view: not all of its corners beyond one side of the clip volume of
// `worldToClip` (row-major; null: every box is in view).
double DistanceToBox(const double m[16], const double* worldToClip, const double lo[3],
  const double hi[3], const double eye[3], bool& inView)
{
  double wlo[3] = { HUGE_VAL, HUGE_VAL, HUGE_VAL }, whi[3] = { -HUGE_VAL, -HUGE_VAL, -HUGE_VAL };
  int outside[6] = { 0, 0, 0, 0, 0, 0 }; // corners beyond -x, +x, -y, +y, -z, +z
  for (int corner = 0; corner < 8; ++corner)
  {
    const double i[3] = { corner & 1 ? hi[0] : lo[0], corner & 2 ? hi[1] : lo[1],
      corner & 4 ? hi[2] : lo[2] };
    double w[3];
    for (int r = 0; r < 3; ++r)
    {
      // Column-major: element (r, c) at m[c * 4 + r].
      w[r] = m[r] * i[0] + m[4 + r] * i[1] + m[8 + r] * i[2] + m[12 + r];
      wlo[r] = std::min(wlo[r], w[r]);
      whi[r] = std::max(whi[r], w[r]);
    }
    if (worldToClip)
    {
      double clip[4];
      for (int r = 0; r < 4; ++r)
      {
        const double* row = worldToClip + 4 * r;
        clip[r] = row[0] * w[0] + row[1] * w[1] + row[2] * w[2] + row[3];
      }
      for (int a = 0; a < 3; ++a)
      {
        outside[2 * a] += clip[a] < -clip[3] ? 1 : 0;
        outside[2 * a + 1] += clip[a] > clip[3] ? 1 : 0;
      }
    }
  }
  inView = std::find(outside, outside + 6, 8) == outside + 6;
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
  const double* worldToClip, std::vector<signed char>& levels)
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
  // Per level: the wanted finest bricks inside each brick, those drawn from it (users), and
  // whether the refinement reached it (assigned: its wanted bricks are drawn from it or finer).
  std::vector<std::vector<int>> inside(layout.Levels), users(layout.Levels);
  std::vector<std::vector<unsigned char>> assigned(layout.Levels);
  int grids[8][3];
  for (int l = 0; l < layout.Levels; ++l)
  {
    layout.LevelBricks(l, grids[l]);
    inside[l].assign(static_cast<size_t>(layout.LevelBrickCount(l)), 0);
    users[l].assign(inside[l].size(), 0);
    assigned[l].assign(inside[l].size(), 0);
  }
  auto index = [&](int l, const int b[3])
  { return (static_cast<vtkIdType>(b[2]) * grids[l][1] + b[1]) * grids[l][0] + b[0]; };
  auto coords = [&](int l, vtkIdType c, int b[3])
  {
    b[0] = static_cast<int>(c % grids[l][0]);
    b[1] = static_cast<int>((c / grids[l][0]) % grids[l][1]);
    b[2] = static_cast<int>(c / (static_cast<vtkIdType>(grids[l][0]) * grids[l][1]));
  };
  for (vtkIdType k = 0; k < count; ++k)
  {
    if (wanted.empty() || wanted[k])
    {
      int f[3];
      coords(0, k, f);
      for (int l = 0; l < layout.Levels; ++l)
      {
        const int b[3] = { f[0] >> l, f[1] >> l, f[2] >> l };
        ++inside[l][index(l, b)];
      }
    }
  }
  // Every wanted brick at the coarsest level.
  long long slots = 0;
  for (size_t c = 0; c < inside[top].size(); ++c)
  {
    users[top][c] = inside[top][c];
    assigned[top][c] = inside[top][c] > 0 ? 1 : 0;
    slots += assigned[top][c];
  }
  const long long available = layout.SlotCount();
  if (slots > available)
  {
    return -1;
  }
  // Refinements, most important first: a child brick (level l) of a brick drawn at level l + 1
  // takes its wanted bricks over: one slot more, none when it was the parent's last user. Its
  // importance: 2^(l+1) over its distance from the eye, far below every brick in view when it
  // is out of view.
  using Entry = std::tuple<double, int, vtkIdType>; // importance, level, -brick
  std::priority_queue<Entry> queue;
  const int* n = layout.BrickDims;
  auto pushChildren = [&](int l, vtkIdType c)
  {
    int b[3];
    coords(l, c, b);
    for (int corner = 0; corner < 8; ++corner)
    {
      const int ch[3] = { 2 * b[0] + (corner & 1), 2 * b[1] + ((corner >> 1) & 1),
        2 * b[2] + ((corner >> 2) & 1) };
      if (ch[0] >= grids[l - 1][0] || ch[1] >= grids[l - 1][1] || ch[2] >= grids[l - 1][2])
      {
        continue;
      }
      const vtkIdType child = index(l - 1, ch);
      if (inside[l - 1][child] == 0)
      {
        continue;
      }
      double lo[3], hi[3];
      for (int a = 0; a < 3; ++a)
      {
        lo[a] = std::min(static_cast<double>(ch[a]) * (n[a] << (l - 1)), dims[a] - 1.0);
        hi[a] = std::min(static_cast<double>(ch[a] + 1) * (n[a] << (l - 1)), dims[a] - 1.0);
      }
      bool inView = true;
      const double d = DistanceToBox(indexToWorld, worldToClip, lo, hi, eye, inView);
      const double importance = (d > 0.0 ? (1 << l) / d : HUGE_VAL) * (inView ? 1.0 : 1e-9);
      queue.emplace(importance, l - 1, -child);
    }
  };
  for (vtkIdType c = 0; c < static_cast<vtkIdType>(inside[top].size()); ++c)
  {
    if (assigned[top][c])
    {
      pushChildren(top, c);
    }
  }
  while (!queue.empty())
  {
    const Entry e = queue.top();
    queue.pop();
    const int l = std::get<1>(e);
    const vtkIdType c = -std::get<2>(e);
    int b[3];
    coords(l, c, b);
    const int pb[3] = { b[0] >> 1, b[1] >> 1, b[2] >> 1 };
    const vtkIdType parent = index(l + 1, pb);
    const long long cost = users[l + 1][parent] == inside[l][c] ? 0 : 1;
    if (slots + cost > available)
    {
      continue; // stays at level l + 1; a cheaper brick may still fit
    }
    slots += cost;
    users[l + 1][parent] -= inside[l][c];
    users[l][c] = inside[l][c];
    assigned[l][c] = 1;
    if (l > 0)
    {
      pushChildren(l, c);
    }
  }
  // Each wanted finest brick: the finest level the refinement reached for it.
  levels.assign(static_cast<size_t>(count), -1);
  for (vtkIdType k = 0; k < count; ++k)
  {
    if (!(wanted.empty() || wanted[k]))
    {
      continue;
    }
    int f[3];
    coords(0, k, f);
    for (int l = 0; l < layout.Levels; ++l)
    {
      const int b[3] = { f[0] >> l, f[1] >> l, f[2] >> l };
      if (assigned[l][index(l, b)])
      {
        levels[k] = static_cast<signed char>(l);
        break;
      }
    }
  }
  return slots;
}
}
