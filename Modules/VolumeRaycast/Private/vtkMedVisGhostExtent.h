/**
 * @file   vtkMedVisGhostExtent.h
 * @brief  The part of an image piece that is its own: the extent without ghost cells.
 *
 * A piece of a distributed image (ParaView's ranks) may carry ghost layers, copies of its
 * neighbours' data, marked in the cell ghost array (vtkDataSetAttributes::GhostArrayName(), flag
 * DUPLICATECELL) or, without one, in the point ghost array (DUPLICATEPOINT). The mapper keeps them
 * in the texture, so that gradients and interpolation near the piece's faces see the neighbour's
 * data, and limits its rays to the extent computed here, so that two pieces never draw the same
 * stretch twice. Not done here: the conversion to texture space (vtkMedVisRayGeometry, the one
 * place frames convert). Cost: without a ghost array nothing; with one a scan from each end of
 * the array up to the first owned cell (about one ghost slab), since an image piece's owned cells
 * form a box.
 */
#ifndef vtkMedVisGhostExtent_h
#define vtkMedVisGhostExtent_h

class vtkImageData;

namespace medvis
{
/**
 * The point extent (VTK's absolute indices, within image->GetExtent()) spanned by the image's own
 * cells, or by its own points when it has only a point ghost array. Returns false, with the whole
 * extent, when the image has no ghost array, or no owned cell at all.
 */
bool NonGhostExtent(vtkImageData* image, int extent[6]);
}

#endif
