/**
 * @file   vtkMedVisCropping.h
 * @brief  vtkVolumeMapper's cropping (SetCropping, SetCroppingRegionPlanes,
 *         SetCroppingRegionFlags), moved into a volume frame and cut into per-ray visible
 *         segments, in double. The one definition: vtkMedVisRaycastMapper uploads the prepared
 *         regions as uniforms and repeats CropSegments in GLSL
 *         (Shaders/medvis_raycast_cropping.glsl); vtkMedVisReferenceRaycaster calls it.
 *
 * VTK 9.1's meaning, as vtkOpenGLGPUVolumeRayCastMapper implements it: the six region planes
 * (xmin, xmax, ymin, ymax, zmin, zmax) are in the data frame along the index axes (VTK's
 * "dataset" coordinates, origin + spacing * index per axis; the direction matrix and the
 * vtkVolume's matrix move them with the data). Along each axis a point lies in cell 0 where
 * x < p0, in cell 1 where p0 <= x < p1 and in cell 2 where x >= max(p0, p1) (VTK's test, which
 * leaves cell 1 empty for p0 > p1). The 27 regions are numbered x + 3 y + 9 z (cells 0..2 per
 * axis) and region r is visible where bit r of CroppingRegionFlags is set (VTK's presets:
 * sub-volume 0x2000, fence 0x2ebfeba, inverted fence 0x5140145, cross 0x417410, inverted
 * cross 0x7be8bef).
 *
 * Per ray, exactly (like clip planes): the ray is cut at its crossings with the six planes, each
 * piece takes the region of its midpoint, and consecutive visible pieces are merged, so that a
 * crop whose visible cells are contiguous along a ray yields the ray's interval itself (an
 * all-on crop samples as no crop). A piece is visible or not as a whole; a ray lying in a region
 * plane belongs to the cell the >= test gives, i.e. the cell above the plane, also where the
 * ray comes out a rounding off it (RayRounding, vtkMedVisRayGeometry.h; the GLSL the same at
 * float precision). So a region plane on the box's lower face keeps the rays in that face and
 * one on its upper face crops them away (TestMedVisStress face-crop). A ray crosses at most 7
 * cells, so at most 4 visible segments come out of one input interval (CropMaxSegments).
 *
 * Cost: 6 divisions and a sort of 6 values per ray and input segment. No OpenGL
 * (Testing/Cxx/TestMedVisRaycastCropping.cxx tests it directly too).
 */
#ifndef vtkMedVisCropping_h
#define vtkMedVisCropping_h

#include <glm/glm.hpp>

class vtkImageData;
class vtkVolumeMapper;

namespace medvis
{
/** Visible segments one input interval can give at most (7 cells, every other one visible). */
constexpr int CropMaxSegments = 4;
/** Visible segments of one ray at most: clipping's up to 2, each cut into up to 4 by cropping. */
constexpr int MaxRaySegments = 2 * CropMaxSegments;

/** The cropping of one frame, in one volume frame (index or texture space). */
struct CropRegions
{
  bool Enabled = false;
  glm::dvec3 Lo{ 0.0 }; // per axis, the lower cut in the frame (Lo <= Hi)
  glm::dvec3 Hi{ 0.0 };
  int Flags = 0; // bit x + 3y + 9z: cell (x, y, z) counted in increasing frame coordinate
};

/** The region index (x + 3y + 9z) of a point in the frame of `crop`. */
int CropRegionAt(const CropRegions& crop, const glm::dvec3& p);

/**
 * The cropping of `mapper` for `image` in index space (continuous index from the extent's
 * minimum): disabled when the mapper's Cropping is off. Negative spacing reverses an axis:
 * its cells and flags are reordered so that cell 0 is always the lowest index.
 */
CropRegions CropRegionsInIndex(vtkVolumeMapper* mapper, vtkImageData* image);

/** The same regions in texture space ((index + 0.5) / dims). */
CropRegions CropRegionsInTexture(const CropRegions& index, const glm::ivec3& dims);

/**
 * The visible parts of [s0, s1] on the ray origin + s*dir (frame of `crop`), written as
 * [begin, end] pairs into `segments` (up to CropMaxSegments, begin < end); returns how many.
 * Disabled cropping: [s0, s1] itself.
 */
int CropSegments(const CropRegions& crop, const glm::dvec3& origin, const glm::dvec3& dir,
  double s0, double s1, double segments[2 * CropMaxSegments]);

/**
 * Cuts the `count` segments of `segments` (pairs, e.g. from ClipSegments) by the cropping, in
 * place; `segments` must hold 2 * count * CropMaxSegments values. Returns the new count.
 */
int CropAllSegments(const CropRegions& crop, const glm::dvec3& origin, const glm::dvec3& dir,
  double* segments, int count);
}

#endif
