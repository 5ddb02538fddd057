// medvis_raycast_atlas.glsl: the one function that reads the volume, sampleVolume(p) at a texture
// position p of the whole volume ([0,1]^3, texel centres at (i + 0.5) / dims). Every fetch of
// the scalars goes through it: values (sampleT), gradients, isosurface refinement, slices.
// Joined into medvis_raycast_common.glsl at its tag MEDVIS::Atlas.
//
// Without MEDVIS_ATLAS it is the one 3D texture's texture(), exactly as before. With it the volume
// lives in bricks (vtkMedVisBrickAtlas.h): the page table gives the atlas texel origin of the
// slot that holds p's brick, and p's position in that brick gives the atlas position. The brick is
// that of x = p * dims - 0.5 (voxel index), clamped to the first and last texel centres, which is
// what CLAMP_TO_EDGE filtering returns beyond them; x lies in brick floor(x) / N, and both texels
// a linear (or nearest) fetch reads, floor(x) and floor(x) + 1, are in that brick's slot (its N
// core voxels and their high neighbour). Integer division picks the brick: exact at brick faces.
// (N per axis: an axis shorter than N is one brick of its own length.)
//
// A level per brick (over the budget): the page's w is the level s (1, 2, 4, 8) the brick is
// drawn at. Level s's voxel j sits on fine index s j, so x / s is the position in that level's
// voxels, and the level's brick that covers this one (brick / s: s^3 finest bricks per coarse
// brick, N of its voxels in a slot of the same size) holds x / s in [0, N) of its slot: the
// same look-up. For s = 1 every operation is the full-resolution one (x / 1 and brick / 1 exact).
//
// A brick that is not resident (vtkMedVisBrickAtlas.h, residency: every value in its slot is
// transparent under the current table and window) has x = -1 in the page table and its minimum
// in w: that value stands for every sample in it, transparent as all of them would be.

#ifdef MEDVIS_ATLAS
uniform sampler3D in_atlas;     // the bricks' slots, 1-4 channels (components), native precision
uniform sampler3D in_pageTable; // per finest brick: xyz = atlas texel origin of the slot that
                                // holds it, w = its level s (x < 0: not resident, w = minimum)
uniform vec3 in_atlasVolumeDims; // voxels of the whole volume along each axis
uniform vec3 in_atlasInvSize;    // 1 / texels of the atlas along each axis
uniform vec3 in_atlasBrick;      // core voxels of a brick along each axis (N, or the axis)

vec4 sampleVolume(vec3 p)
{
  // The voxel index of the volume.
  vec3 x = clamp(p * in_atlasVolumeDims - 0.5, vec3(0.0), in_atlasVolumeDims - 1.0);
  ivec3 n = ivec3(in_atlasBrick);         // integers, exact in float
  ivec3 brick = ivec3(x) / n;             // x >= 0: the conversion is floor
  vec4 page = texelFetch(in_pageTable, brick, 0);
  if (page.x < 0.0)
  {
    return vec4(page.w);
  }
  // Its level's voxel index (s a power of two: exact), and the level's brick holding it.
  vec3 local = x / page.w - vec3((brick / int(page.w)) * n); // in [0, N): exact (Sterbenz)
  return texture(in_atlas, (page.xyz + local + 0.5) * in_atlasInvSize);
}

// The level s the volume is drawn at around p (1 at full resolution): gradients difference
// over s voxels there, the coarse level's own spacing.
float sampleLevel(vec3 p)
{
  vec3 x = clamp(p * in_atlasVolumeDims - 0.5, vec3(0.0), in_atlasVolumeDims - 1.0);
  vec4 page = texelFetch(in_pageTable, ivec3(x) / ivec3(in_atlasBrick), 0);
  return page.x < 0.0 ? 1.0 : page.w;
}
#else
vec4 sampleVolume(vec3 p)
{
  return texture(in_volume, p);
}

float sampleLevel(vec3 p)
{
  return 1.0;
}
#endif
