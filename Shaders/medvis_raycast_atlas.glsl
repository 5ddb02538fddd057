// medvis_raycast_atlas.glsl: the one function that reads the volume, sampleVolume(p) at a texture
// position p of the whole volume ([0,1]^3, texel centres at (i + 0.5) / dims). Every fetch of
// the scalars goes through it: values (sampleT), gradients, isosurface refinement, slices.
// Joined into medvis_raycast_common.glsl at its tag MEDVIS::Atlas. (A coarser level over the
// budget: the index is that level's, vtkMedVisBrickAtlas.h; clamped to its last voxel centre.)
//
// Without MEDVIS_ATLAS it is the one 3D texture's texture(), exactly as before. With it the volume
// lives in bricks (vtkMedVisBrickAtlas.h): the page table gives the atlas texel origin of the
// brick that holds p, and p's position in that brick gives the atlas position. The brick is that
// of x = p * dims - 0.5 (voxel index), clamped to the first and last texel centres, which is what
// CLAMP_TO_EDGE filtering returns beyond them; x lies in brick floor(x) / N, and both texels a
// linear (or nearest) fetch reads, floor(x) and floor(x) + 1, are in that brick's slot (its N core
// voxels and their high neighbour). Integer division picks the brick: exact at brick faces. (N
// per axis: an axis shorter than N is one brick of its own length.)
//
// A brick that is not resident (vtkMedVisBrickAtlas.h, residency: every value in its slot is
// transparent under the current table and window) has x = -1 in the page table and its minimum
// in w: that value stands for every sample in it, transparent as all of them would be.

#ifdef MEDVIS_ATLAS
uniform sampler3D in_atlas;     // the bricks' slots, 1-4 channels (components), native precision
uniform sampler3D in_pageTable; // per brick: xyz = atlas texel origin (x < 0: not resident, w)
uniform vec3 in_atlasVolumeDims; // voxels of the whole volume along each axis
uniform vec3 in_atlasLevelLast;  // the last voxel index of the stored level along each axis
uniform vec2 in_atlasLevel;      // (s, (s - 1) / 2): level voxel j is on fine index s j + (s-1)/2
uniform vec3 in_atlasInvSize;    // 1 / texels of the atlas along each axis
uniform vec3 in_atlasBrick;      // core voxels of a brick along each axis (N, or the axis)

vec4 sampleVolume(vec3 p)
{
  // The index of the stored level (s = 1: the volume's own, the same value as p * dims - 0.5).
  vec3 x = clamp((p * in_atlasVolumeDims - 0.5 - in_atlasLevel.y) / in_atlasLevel.x, vec3(0.0),
    in_atlasLevelLast);
  ivec3 n = ivec3(in_atlasBrick);         // integers, exact in float
  ivec3 brick = ivec3(x) / n;             // x >= 0: the conversion is floor
  vec4 page = texelFetch(in_pageTable, brick, 0);
  if (page.x < 0.0)
  {
    return vec4(page.w);
  }
  vec3 slot = page.xyz;
  vec3 local = x - vec3(brick * n);       // in [0, N): exact (Sterbenz)
  return texture(in_atlas, (slot + local + 0.5) * in_atlasInvSize);
}
#else
vec4 sampleVolume(vec3 p)
{
  return texture(in_volume, p);
}
#endif
