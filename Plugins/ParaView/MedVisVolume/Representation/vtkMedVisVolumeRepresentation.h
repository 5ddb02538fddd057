/**
 * @class   vtkMedVisVolumeRepresentation
 * @brief   ParaView's "MedVis Volume": image data drawn by vtkMedVisRaycastMapper.
 *
 * What it does: ParaView's image volume representation (data delivery, ordered compositing of
 * the ranks' pieces, the colour and opacity functions, shading, isosurface values, cropping, all
 * shared with ParaView's own "Volume") with our mapper in place of ParaView's, and the mapper's
 * own settings as proxy properties (MedVisVolumeRepresentation.xml): the window [lo, hi] with
 * below/above overrides, the blend mode (composite, MIP, MinIP, average, additive, isosurface,
 * DRR), the sample distance, empty-space skipping, jittering, clip planes in keep or cut-away mode,
 * and a preset of the project's library in place of ParaView's colour map and opacity function.
 *
 * Across ranks: ParaView 5.11 blends the ranks' images front to back with "over" in visibility
 * order (ordered compositing), which is right for composite and isosurface. MIP and MinIP on
 * more than one rank ask the view for no ordered compositing (ProcessViewRequest), so IceT
 * composites by depth (the nearest wins), and each rank writes its extreme as depth
 * (vtkMedVisRaycastMapper::ExtremeInDepth): the nearest is the global extreme. That depth is a
 * value, not a place, so MIP and MinIP on several ranks are refused beside any other visible 3D
 * object with something to draw on any rank (its depth would be compared with values; and if
 * it needs ordered compositing, the view would blend by "over"). Average, additive and DRR
 * cannot be combined by either and are refused with more than one rank. A refusal is an error
 * naming the cause, and the volume is not drawn.
 *
 * Pieces: it asks the pipeline for GhostLevels (2) ghost layers and, unlike ParaView's own
 * representation (which crops them away, a copy of the piece), hands the piece with its ghosts
 * to the mapper, uncopied (RequestData gives the superclass the piece without its ghost arrays,
 * so that it has nothing to crop, and sets the bounds of the piece's own cells after it): the
 * mapper keeps them in the texture for gradients and interpolation and limits its rays to the
 * piece's own cells, which it reads from the cell ghost array (vtkGhostType) the pipeline marks
 * (Private/vtkMedVisGhostExtent.h); the bounds ParaView orders the ranks by stay the non-ghost
 * ones. With the global sample lattice (on here) the pieces sample the whole volume's points and
 * share one sample on each cut (TestMedVisGhostPieces). Two layers, not one: a piece's last
 * sample lies up to one step beyond its cut and its gradient reaches one voxel further.
 *
 * The mapper is vtkMedVisParaViewRaycastMapper: vtkMedVisRaycastMapper plus a test hook
 * (SetMedVisPieceImagePrefix) with which each rank saves what it drew, so that the tests can
 * hold our pieces' seams to the 1-rank picture apart from ParaView's parallel image path
 * (docs/PARAVIEW.md).
 *
 * Cost: what the mapper costs on each rank's piece; setting a property costs what the mapper's
 * setter costs (the window: two uniforms).
 */
#ifndef vtkMedVisVolumeRepresentation_h
#define vtkMedVisVolumeRepresentation_h

#include "vtkImageVolumeRepresentation.h"
#include "vtkMedVisParaViewVolumeModule.h" // for the export macro

#include "vtkMedVisPresetLibrary.h" // for vtkNew
#include "vtkNew.h"                 // for the members
#include "vtkSmartPointer.h"        // for the members
#include "vtkStringArray.h"         // for vtkNew
#include "vtkVolumeProperty.h"      // for vtkNew

#include <string>

class vtkColorTransferFunction;
class vtkMedVisRaycastMapper;
class vtkPiecewiseFunction;

class VTKMEDVISPARAVIEWVOLUME_EXPORT vtkMedVisVolumeRepresentation
  : public vtkImageVolumeRepresentation
{
public:
  static vtkMedVisVolumeRepresentation* New();
  vtkTypeMacro(vtkMedVisVolumeRepresentation, vtkImageVolumeRepresentation);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** The window [lo, hi] (vtkMedVisRaycastMapper::SetWindow); lo >= hi: the functions' range. */
  void SetMedVisWindow(double lo, double hi);
  /** Overrides below / above the window; a negative value (or red) unsets the override. */
  void SetMedVisBelowWindowOpacity(double opacity);
  void SetMedVisAboveWindowOpacity(double opacity);
  void SetMedVisBelowWindowColor(double r, double g, double b);
  void SetMedVisAboveWindowColor(double r, double g, double b);
  /**
   * The blend mode: vtkVolumeMapper's values (composite 0, MIP 1, MinIP 2, average 3, additive
   * 4, isosurface 5) or vtkMedVisRaycastMapper::DRR_BLEND. ParaView's own BlendMode property of
   * the shared volume settings is ignored by this representation (SetBlendMode).
   */
  void SetMedVisBlendMode(int mode);
  /** DRR attenuation of water per world unit (vtkMedVisRaycastMapper::SetMuWater). */
  void SetMedVisMuWater(double mu);
  /** Sample distance in world units; 0 or less: the smallest voxel spacing (the default). */
  void SetMedVisSampleDistance(double distance);
  void SetMedVisEmptySpaceSkipping(int on);
  void SetMedVisJittering(int on);
  /**
   * A preset of the project's library (vtkMedVisPresetLibrary, the built-in Presets/*.json):
   * its colour and opacity functions, interpolation and unit distance replace ParaView's colour
   * map and opacity function for this representation, and its default window is the window
   * while MedVisWindow is unset. "None" or empty (the default): ParaView's functions. An unknown
   * name is an error; ParaView's functions are then used.
   */
  void SetMedVisPreset(const char* name);
  /** "None", then the names of the built-in presets (the panel's list). */
  vtkStringArray* GetMedVisPresetNames();
  ///@{
  /**
   * ParaView's functions, interpolation and unit distance (its proxy properties), forwarded to
   * the volume property as the superclass does, and kept: a preset replaces them on the property
   * while it is set, and they come back when it is cleared.
   */
  void SetColor(vtkColorTransferFunction* lut);
  void SetScalarOpacity(vtkPiecewiseFunction* pwf);
  void SetScalarOpacityUnitDistance(double distance);
  void SetInterpolationType(int type);
  ///@}
  /** Clip planes in world coordinates: origin and normal, any number; keep (0) or cut away (1). */
  void AddMedVisClipPlane(double ox, double oy, double oz, double nx, double ny, double nz);
  void RemoveAllMedVisClipPlanes();
  void SetMedVisClippingMode(int mode);

  /**
   * Test hook (vtkMedVisParaViewRaycastMapper): each rank saves what it drew to
   * `<prefix>-rank<r>.png`; empty (the default): nothing is saved.
   */
  void SetMedVisPieceImagePrefix(const char* prefix);

  /** Ignored: the blend mode of this representation is MedVisBlendMode (DRR is not in VTK's). */
  void SetBlendMode(int) {}

  vtkMedVisRaycastMapper* GetMedVisMapper() const { return this->MedVisMapper; }

  /**
   * True when `mode` cannot be drawn right across `ranks` ranks; `why` then says so. Composite
   * and isosurface are composited by "over" in visibility order; MIP and MinIP by depth
   * (ComposesByDepth), unless `otherVisibleProps` other 3D objects share the view; average,
   * additive and DRR are refused on more than one rank.
   */
  static bool IsRefusedInParallel(int mode, int ranks, int otherVisibleProps, std::string& why);
  /**
   * True for MIP and MinIP on more than one rank: each rank writes its extreme as depth
   * (vtkMedVisRaycastMapper::ExtremeInDepth) and the view composites by depth, not by "over".
   */
  static bool ComposesByDepth(int mode, int ranks);

protected:
  vtkMedVisVolumeRepresentation();
  ~vtkMedVisVolumeRepresentation() override;

  void UpdateMapperParameters() override;
  /** The superclass's, without ordered compositing where the mode composites by depth. */
  int ProcessViewRequest(vtkInformationRequestKey* request_type, vtkInformation* inInfo,
    vtkInformation* outInfo) override;
  /** Requests GhostLevels ghost layers on top of what the view asks for. */
  int RequestUpdateExtent(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  /**
   * The superclass's, on the piece without its ghost arrays (no crop, no copy), then the ghost
   * arrays back on its copy for the mapper and the own cells' bounds for ordering the ranks.
   */
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  static constexpr int GhostLevels = 2;

  /** The preset's functions and window in place of ParaView's (UpdateMapperParameters). */
  void ApplyMedVisPreset();

  vtkMedVisRaycastMapper* MedVisMapper = nullptr; // owned by Superclass::VolumeMapper
  int MedVisBlendMode = 0;
  bool MedVisWindowSet = false;           // MedVisWindow has lo < hi
  std::string MedVisPreset;               // empty: ParaView's functions
  vtkNew<vtkMedVisPresetLibrary> Presets; // the built-in presets, loaded at the first use
  bool PresetsLoaded = false;
  vtkNew<vtkVolumeProperty> PresetLook; // the preset's functions (ApplyToProperty)
  std::string PresetLookName;           // ... of this preset
  vtkNew<vtkStringArray> PresetNames;
  vtkSmartPointer<vtkColorTransferFunction> ParaViewColor; // what ParaView set (SetColor, ...)
  vtkSmartPointer<vtkPiecewiseFunction> ParaViewOpacity;
  double ParaViewUnitDistance = 1.0;
  int ParaViewInterpolation = 0;
  std::string LastRefusal; // reported once per cause

private:
  vtkMedVisVolumeRepresentation(const vtkMedVisVolumeRepresentation&) = delete;
  void operator=(const vtkMedVisVolumeRepresentation&) = delete;
};

#endif
