#include "vtkMedVisParaViewRaycastMapper.h"

#include "vtkImageData.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkRenderer.h"
#include "vtkUnsignedCharArray.h"
#include "vtk_glew.h"

#include <algorithm>
#include <fstream>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkMedVisParaViewRaycastMapper);

//------------------------------------------------------------------------------
vtkMedVisParaViewRaycastMapper::~vtkMedVisParaViewRaycastMapper()
{
  this->SetPieceImagePrefix(nullptr);
}

//------------------------------------------------------------------------------
void vtkMedVisParaViewRaycastMapper::Render(vtkRenderer* ren, vtkVolume* vol)
{
  this->Superclass::Render(ren, vol);
  if (!this->PieceImagePrefix || !this->PieceImagePrefix[0] || !this->GetLastRenderDrew())
  {
    return;
  }
  // What this rank drew: the framebuffer ParaView renders into (under IceT, the one it reads
  // back next), the renderer's viewport, before anything composites it.
  int width, height, x, y;
  ren->GetTiledSizeAndOrigin(&width, &height, &x, &y);
  vtkNew<vtkUnsignedCharArray> pixels;
  pixels->SetNumberOfComponents(4);
  pixels->SetNumberOfTuples(static_cast<vtkIdType>(width) * height);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(x, y, width, height, GL_RGBA, GL_UNSIGNED_BYTE, pixels->GetPointer(0));
  vtkNew<vtkImageData> image;
  image->SetDimensions(width, height, 1);
  image->GetPointData()->SetScalars(pixels);
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  const int rank = controller ? controller->GetLocalProcessId() : 0;
  const std::string base = std::string(this->PieceImagePrefix) + "-rank" + std::to_string(rank);
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName((base + ".png").c_str());
  writer->SetInputData(image);
  writer->Write();
  // The depth too (what IceT's z-buffer compositing compares: MIP and MinIP on several ranks
  // write their extreme as depth), as raw 32-bit floats, rows bottom up.
  std::vector<float> depth(static_cast<size_t>(width) * height);
  glReadPixels(x, y, width, height, GL_DEPTH_COMPONENT, GL_FLOAT, depth.data());
  std::ofstream depthFile(base + ".depth", std::ios::binary);
  depthFile.write(reinterpret_cast<const char*>(depth.data()),
    static_cast<std::streamsize>(depth.size() * sizeof(float)));
  std::ofstream bounds(base + ".txt");
  bounds.precision(17);
  for (double b : this->PieceBounds)
  {
    bounds << b << " ";
  }
  bounds << "\n";
  std::ofstream piece(base + ".piece");
  piece << "extent";
  for (int e : this->PieceExtent)
  {
    piece << " " << e;
  }
  piece << "\nown";
  for (int e : this->PieceOwnExtent)
  {
    piece << " " << e;
  }
  piece << "\ndecoded-slices " << this->PieceDecodedSlices << "\n";
}

//------------------------------------------------------------------------------
void vtkMedVisParaViewRaycastMapper::SetPieceInput(
  const int extent[6], const int own[6], int decodedSlices)
{
  // Only the test hook reads these: no Modified(), the picture does not depend on them.
  std::copy(extent, extent + 6, this->PieceExtent);
  std::copy(own, own + 6, this->PieceOwnExtent);
  this->PieceDecodedSlices = decodedSlices;
}

//------------------------------------------------------------------------------
void vtkMedVisParaViewRaycastMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "PieceImagePrefix: " << (this->PieceImagePrefix ? this->PieceImagePrefix : "")
     << "\n";
}
